//! \brief The Gresho-Chan vortex scene (Gresho & Chan 1990; SWIFT's GreshoVortex_2D): a 2D
//! lattice of uniform density rotating about the box centre in pressure equilibrium.
#include "scenes/Gresho.hpp"
#include "scenes/Generators.hpp"
#include "scenes/LatticeBlock.hpp"

#include <cmath>

namespace billow::scenes {

double greshoVelocity(double r) {
    if (r < 0.2)
        return 5.0 * r;
    if (r < 0.4)
        return 2.0 - 5.0 * r;
    return 0.0;
}

double greshoPressure(double r, double density, double background_pressure) {
    double p = 0.0;
    if (r < 0.2)
        p = 12.5 * r * r;
    else if (r < 0.4)
        p = 12.5 * r * r + 4.0 - 20.0 * r + 4.0 * std::log(5.0 * r);
    else
        p = -2.0 + 4.0 * std::log(2.0);
    return background_pressure + density * p;
}

ParticleData generateGresho(io::SectionReader& r, const SceneOptions& scene) {
    if (scene.dimension != 2)
        r.fail("generator", "a generator for scene.dimension " + std::to_string(scene.dimension) +
                                " (gresho is a 2D scene: set scene.dimension: 2)");
    for (double L : scene.box)
        if (L < 0.8)
            r.fail("generator", "a box the gresho vortex fits in: box lengths >= 0.8 (the "
                                "vortex has radius 0.4; SWIFT uses [0, 1)^2)");
    const auto [spacing, rho] = Impl::readLatticeKeys(r);
    const double P0 = r.get("background_pressure", 5.0);
    if (!(P0 >= 0.0))
        r.fail("background_pressure", "a pressure >= 0 (the pressure at the centre)");

    ParticleData p = Impl::fillBox(r, scene, spacing, rho, 0.0, {0.0, 0.0, 0.0});

    const double xc = 0.5 * scene.box[0];
    const double yc = 0.5 * scene.box[1];
    const double gm1 = scene.gamma - 1.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const double dx = p.coordinates[3 * k] - xc;
        const double dy = p.coordinates[3 * k + 1] - yc;
        const double radius = std::sqrt(dx * dx + dy * dy);
        // v = v_phi e_phi, anticlockwise; no particle sits at r = 0 unless a count is odd.
        const double v_r = radius > 0.0 ? greshoVelocity(radius) / radius : 0.0;
        p.velocities[3 * k] = -v_r * dy;
        p.velocities[3 * k + 1] = v_r * dx;
        p.internal_energy[k] = greshoPressure(radius, rho, P0) / (gm1 * rho);
    }
    return p;
}

} // namespace billow::scenes
