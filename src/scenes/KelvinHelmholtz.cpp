//! \brief The two-layer Kelvin-Helmholtz scene of Beck et al. (2015) (thesis section 2.2, eq.
//! 2.3-2.5) and Read et al. (2010) (thesis chapter 5): a dense layer |y - L_y/2| < y_int
//! streaming against a light one, equal-mass particles on cubic lattices, in pressure
//! equilibrium, seeded by the v_y perturbation of eq. 2.4 (or unperturbed with amplitude 0).
#include "scenes/Generators.hpp"
#include "scenes/LatticeBlock.hpp"

#include "core/Units.hpp"

#include <cmath>
#include <cstdio>

namespace billow::scenes {

namespace {

//! One layer: density, temperature or pressure, x-velocity.
struct Layer {
    double density;     //!< mass density
    double pressure;    //!< thermal pressure (from the temperature when that is given)
    double velocity;    //!< x-velocity
    double temperature; //!< K, or 0 when the deck gave a pressure
};

//! k_B T / (mu m_p) in internal velocity units squared: P = rho (k_B T / mu m_p).
double pressurePerDensity(double T, const Units& units) {
    const double v = units.velocity_in_cm_per_s;
    return cgs::boltzmann * T / (units.mean_molecular_weight * cgs::proton_mass * v * v);
}

Layer readLayer(io::SectionReader& r, const std::string& key, const Layer& fallback,
                const Units& units) {
    io::SectionReader s = r.section(key);
    Layer layer = fallback;
    layer.density = s.get("density", fallback.density);
    if (!(layer.density > 0.0))
        s.fail("density", "a positive density");
    if (s.has("pressure") && s.has("temperature"))
        s.fail("pressure", "either pressure or temperature, not both");
    if (s.has("pressure")) {
        layer.pressure = s.get("pressure", 1.0);
        layer.temperature = 0.0;
        if (!(layer.pressure > 0.0))
            s.fail("pressure", "a positive pressure");
    } else {
        layer.temperature = s.get("temperature", fallback.temperature);
        if (!(layer.temperature > 0.0))
            s.fail("temperature", "a positive temperature in K (scene units from units:)");
        layer.pressure = layer.density * pressurePerDensity(layer.temperature, units);
    }
    layer.velocity = s.get("velocity", fallback.velocity);
    s.finish();
    return layer;
}

} // namespace

ParticleData generateKelvinHelmholtz(io::SectionReader& r, const SceneOptions& scene,
                                     const Units& units) {
    const int dim = scene.dimension;
    if (dim < 2)
        r.fail("generator", "a 2D or 3D scene (scene.dimension) for kelvin_helmholtz");
    const double Ly = scene.box[1];
    const double base_spacing = r.get("spacing", Ly / 256.0);
    if (!(base_spacing > 0.0))
        r.fail("spacing", "a positive length (the light layer's lattice spacing)");
    const double resolution = r.get("resolution", 1.0);
    if (!(resolution > 0.0))
        r.fail("resolution", "a positive factor on the particles per unit length");
    const double spacing = base_spacing / resolution;
    const double y_int = r.get("interface", Ly / 4.0);
    if (!(y_int > 0.0 && y_int < Ly / 2.0))
        r.fail("interface", "a half-width of the dense layer in (0, L_y / 2)");
    // Defaults: Beck et al. (2015), thesis section 2.2 (internal units of table 2.1).
    const Layer dense = readLayer(r, "dense", {6.26e-8, 0.0, -40.0, 2.5e6}, units);
    const Layer light = readLayer(r, "light", {3.13e-8, 0.0, 40.0, 5e6}, units);
    if (std::abs(dense.pressure / light.pressure - 1.0) > 1e-6)
        r.fail("dense", "a layer in pressure equilibrium with the light one (P = " +
                            Impl::formatNumber(dense.pressure) + " against " +
                            Impl::formatNumber(light.pressure) + ")");
    io::SectionReader seed = r.section("perturbation");
    const double dv_y = seed.get("amplitude", 4.0);
    const double lambda = seed.get("wavelength", 128.0);
    if (!(lambda > 0.0))
        seed.fail("wavelength", "a positive wavelength");
    const double sigma = seed.get("width", 0.2 * lambda);
    if (!(sigma > 0.0))
        seed.fail("width", "a positive width (sigma of eq. 2.4)");
    seed.finish();

    ParticleData p;
    p.dimension = dim;
    p.box = scene.box;
    const double mass = light.density * std::pow(spacing, dim);
    const double y_lo = 0.5 * Ly - y_int, y_hi = 0.5 * Ly + y_int;
    // Light below, dense in the middle, light above; each slab tiled with whole cells.
    const double rho_below = Impl::appendSlab(p, scene.box, dim, 0.0, y_lo, light.density, mass);
    const std::size_t n_below = p.size();
    const double rho_dense = Impl::appendSlab(p, scene.box, dim, y_lo, y_hi, dense.density, mass);
    const std::size_t n_dense = p.size();
    const double rho_above = Impl::appendSlab(p, scene.box, dim, y_hi, Ly, light.density, mass);
    auto check = [&](double realised, double nominal) {
        if (std::abs(realised / nominal - 1.0) > 1e-2)
            r.fail("spacing", "a spacing whose equal-mass lattices tile each layer with whole "
                              "cells to 1% in density (got " +
                                  Impl::formatNumber(realised) + " for " +
                                  Impl::formatNumber(nominal) + ")");
    };
    check(rho_below, light.density);
    check(rho_dense, dense.density);
    check(rho_above, light.density);
    // Exact pressure equilibrium on the realised densities (T then matches to the 1% above).
    const double gm1 = scene.gamma - 1.0;
    const double pi = 3.14159265358979323846;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const bool in_dense = k >= n_below && k < n_dense;
        const Layer& layer = in_dense ? dense : light;
        const double rho = in_dense ? rho_dense : (k < n_below ? rho_below : rho_above);
        p.internal_energy[k] = layer.pressure / (gm1 * rho);
        const double x = p.coordinates[3 * k], y = p.coordinates[3 * k + 1] - 0.5 * Ly;
        p.velocities[3 * k] = layer.velocity;
        // Eq. 2.4: opposite phases at the two interfaces.
        const double up = (y - y_int) / sigma, down = (y + y_int) / sigma;
        p.velocities[3 * k + 1] =
            -dv_y * (std::sin(2.0 * pi * (x + 0.5 * lambda) / lambda) * std::exp(-up * up) +
                     std::sin(2.0 * pi * x / lambda) * std::exp(-down * down));
    }
    Impl::numberParticles(p);

    // The numbers the thesis quotes for its set-up: Mach numbers and tau_KH (eq. 2.5).
    const double c_dense = std::sqrt(scene.gamma * dense.pressure / dense.density);
    const double c_light = std::sqrt(scene.gamma * light.pressure / light.density);
    const double dv_x = std::abs(light.velocity - dense.velocity);
    const double tau = dv_x > 0.0 ? lambda / dv_x * (dense.density + light.density) /
                                        std::sqrt(dense.density * light.density)
                                  : 0.0;
    std::printf("billow: kelvin_helmholtz: %zu particles (%zu dense), Mach %.3g (dense) and %.3g "
                "(light), tau_KH = %.4g (eq. 2.5), realised densities %.6g and %.6g\n",
                p.size(), n_dense - n_below, std::abs(dense.velocity) / c_dense,
                std::abs(light.velocity) / c_light, tau, rho_dense, rho_below);
    return p;
}

} // namespace billow::scenes
