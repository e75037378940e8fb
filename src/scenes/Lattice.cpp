//! \brief The uniform-lattice scene: a periodic box of gas at rest or in uniform motion.
#include "scenes/Generators.hpp"

#include <cmath>

namespace billow::scenes {

io::ParticleData generateLattice(io::SectionReader& r, const io::SceneParams& scene) {
    const int dim = scene.dimension;
    const double spacing = r.require<double>("spacing");
    if (!(spacing > 0.0))
        r.fail("spacing", "a positive length");
    const double rho = r.get("density", 1.0);
    if (!(rho > 0.0))
        r.fail("density", "a positive density");
    if (r.has("pressure") && r.has("internal_energy"))
        r.fail("pressure", "either pressure or internal_energy, not both");
    double u = 1.0;
    if (r.has("pressure")) {
        const double P = r.get("pressure", 1.0);
        if (!(P >= 0.0))
            r.fail("pressure", "a pressure >= 0");
        u = P / ((scene.gamma - 1.0) * rho);
    } else {
        u = r.get("internal_energy", u);
        if (!(u >= 0.0))
            r.fail("internal_energy", "an energy >= 0");
    }
    const auto velocity = r.get("velocity", std::vector<double>(dim, 0.0));
    if (static_cast<int>(velocity.size()) != dim)
        r.fail("velocity", "one component per dimension (" + std::to_string(dim) + ")");

    long cells[3] = {1, 1, 1};
    std::size_t n = 1;
    for (int d = 0; d < dim; ++d) {
        const double count = scene.box[d] / spacing;
        cells[d] = std::lround(count);
        if (cells[d] < 1 || std::abs(count - cells[d]) > 1e-9 * count)
            r.fail("spacing", "a spacing that divides every box length (box length " +
                                  std::to_string(scene.box[d]) + " along dimension " +
                                  std::to_string(d) + ")");
        n *= static_cast<std::size_t>(cells[d]);
    }

    io::ParticleData p;
    p.dimension = dim;
    p.box = scene.box;
    p.coordinates.assign(3 * n, 0.0);
    p.velocities.assign(3 * n, 0.0);
    p.masses.assign(n, rho * std::pow(spacing, dim));
    p.internal_energy.assign(n, u);
    p.ids.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t rest = k;
        for (int d = 0; d < dim; ++d) {
            const long c = static_cast<long>(rest % cells[d]);
            rest /= cells[d];
            p.coordinates[3 * k + d] = (c + 0.5) * spacing;
            p.velocities[3 * k + d] = velocity[d];
        }
        p.ids[k] = static_cast<std::int64_t>(k + 1);
    }
    return p;
}

} // namespace billow::scenes
