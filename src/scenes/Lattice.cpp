//! \brief The uniform-lattice scene: a periodic box of gas at rest or in uniform motion,
//! optionally with a seeded random displacement of every particle.
#include "scenes/Generators.hpp"
#include "scenes/LatticeBlock.hpp"

#include <cmath>

namespace billow::scenes {

ParticleData generateLattice(io::SectionReader& r, const SceneOptions& scene) {
    const int dim = scene.dimension;
    const auto [spacing, rho] = Impl::readLatticeKeys(r);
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
    const double jitter = r.get("jitter", 0.0);
    if (!(jitter >= 0.0 && jitter < 0.5))
        r.fail("jitter", "a fraction of the spacing in [0, 0.5)");
    const int seed = r.get("seed", 1);

    std::array<double, 3> v = {0.0, 0.0, 0.0};
    for (int d = 0; d < dim; ++d)
        v[d] = velocity[d];
    ParticleData p = Impl::fillBox(r, scene, spacing, rho, u, v);
    // Displacement in [-jitter, jitter) spacings per component: the counter-th draw of the
    // seed's stream, counter = 3 * index + component, so it depends on nothing but the seed.
    if (jitter > 0.0)
        for (std::size_t k = 0; k < p.size(); ++k)
            for (int d = 0; d < dim; ++d) {
                const double xi = Impl::uniform01(static_cast<std::uint64_t>(seed), 3 * k + d);
                p.coordinates[3 * k + d] += (2.0 * xi - 1.0) * jitter * spacing;
            }
    return p;
}

} // namespace billow::scenes
