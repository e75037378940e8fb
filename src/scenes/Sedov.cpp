//! \brief The Sedov-Taylor blast scene: a uniform cold lattice with energy E deposited in the
//! particles near the box centre (Sedov 1959; SWIFT's examples/HydroTests/SedovBlast_*).
#include "scenes/Generators.hpp"
#include "scenes/LatticeBlock.hpp"

#include <cmath>

namespace billow::scenes {

ParticleData generateSedov(io::SectionReader& r, const SceneOptions& scene) {
    const int dim = scene.dimension;
    const auto [spacing, rho] = Impl::readLatticeKeys(r);
    const double P = r.get("pressure", 1e-6);
    if (!(P >= 0.0))
        r.fail("pressure", "a pressure >= 0");
    const double E = r.get("energy", 1.0);
    if (!(E > 0.0))
        r.fail("energy", "a positive blast energy");
    const double R = r.get("injection_radius", 2.0 * spacing);
    if (!(R > 0.0))
        r.fail("injection_radius", "a positive radius");

    ParticleData p =
        Impl::fillBox(r, scene, spacing, rho, P / ((scene.gamma - 1.0) * rho), {0.0, 0.0, 0.0});
    const double mass = p.masses[0]; // fillBox makes at least one cell
    long cells[3] = {1, 1, 1};       // fillBox checked that the spacing divides the box
    for (int d = 0; d < dim; ++d)
        cells[d] = std::lround(scene.box[d] / spacing);

    // Distances to the centre L/2 = n s / 2 in half spacings are integers, 2 c + 1 - n, so the
    // choice of particles is exact: r <= R, shells at exactly R included.
    const double limit = 2.0 * R / spacing;
    const double limit2 = limit * limit * (1.0 + 1e-12);
    std::vector<std::size_t> blast;
    long nearest2 = -1;
    for (std::size_t k = 0; k < p.size(); ++k) {
        std::size_t rest = k;
        long k2 = 0;
        for (int d = 0; d < dim; ++d) {
            const long c = static_cast<long>(rest % cells[d]);
            rest /= cells[d];
            const long half = 2 * c + 1 - cells[d];
            k2 += half * half;
        }
        if (nearest2 < 0 || k2 < nearest2)
            nearest2 = k2;
        if (static_cast<double>(k2) <= limit2)
            blast.push_back(k);
    }
    if (blast.empty())
        r.fail("injection_radius",
               "a radius reaching at least one particle (the nearest lie at " +
                   std::to_string(0.5 * spacing * std::sqrt(static_cast<double>(nearest2))) +
                   " from the centre)");
    const double du = E / (static_cast<double>(blast.size()) * mass);
    for (std::size_t k : blast)
        p.internal_energy[k] += du;
    return p;
}

} // namespace billow::scenes
