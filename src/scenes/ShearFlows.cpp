//! \brief Smooth shear flows on a uniform lattice: SWIFT's linear-ramp KHI growth-rate set-up,
//! the McNally et al. (2012) well-posed KHI, and the decaying shear wave v_x = A sin(k y) of
//! the viscosity tests. Coordinates are y in [0, L_y) with interfaces at L_y / 4 and 3 L_y / 4.
#include "scenes/Generators.hpp"
#include "scenes/LatticeBlock.hpp"

#include <cmath>

namespace billow::scenes {

namespace {

constexpr double kPi = 3.14159265358979323846;

//! The keys every smooth-flow generator shares: spacing, pressure, dimension >= 2.
struct FlowKeys {
    double spacing;  //!< lattice spacing
    double pressure; //!< uniform pressure
};

FlowKeys readFlowKeys(io::SectionReader& r, const SceneOptions& scene, double P_default) {
    if (scene.dimension < 2)
        r.fail("generator", "a 2D or 3D scene (scene.dimension) for a shear flow");
    FlowKeys k{r.require<double>("spacing"), r.get("pressure", P_default)};
    if (!(k.spacing > 0.0))
        r.fail("spacing", "a positive length");
    if (!(k.pressure > 0.0))
        r.fail("pressure", "a positive pressure");
    return k;
}

//! Sets u = P / ((gamma - 1) rho(y)), m = rho(y) V and v from `profile(x, y, rho, v)`.
template <class Profile>
void applyProfile(ParticleData& p, const SceneOptions& scene, double spacing, double P,
                  const Profile& profile) {
    const double volume = std::pow(spacing, scene.dimension);
    for (std::size_t k = 0; k < p.size(); ++k) {
        double rho = 1.0, v[2] = {0.0, 0.0};
        profile(p.coordinates[3 * k], p.coordinates[3 * k + 1], rho, v);
        p.masses[k] = rho * volume;
        p.internal_energy[k] = P / ((scene.gamma - 1.0) * rho);
        p.velocities[3 * k] = v[0];
        p.velocities[3 * k + 1] = v[1];
    }
}

} // namespace

ParticleData generateShearRamp(io::SectionReader& r, const SceneOptions& scene) {
    const auto keys = readFlowKeys(r, scene, 2.5);
    const double rho = r.get("density", 1.0);
    if (!(rho > 0.0))
        r.fail("density", "a positive density");
    const double v_in = r.get("inner_velocity", 0.5);
    const double v_out = r.get("outer_velocity", -0.5);
    const double Ly = scene.box[1];
    const double d = r.get("ramp_half_width", 0.0317 * Ly);
    if (!(d > 0.0 && d < 0.25 * Ly))
        r.fail("ramp_half_width", "a half-width in (0, L_y / 4)");
    const double A = r.get("amplitude", 5e-4);
    const double lambda = r.get("wavelength", 0.5 * scene.box[0]);
    if (!(lambda > 0.0))
        r.fail("wavelength", "a positive wavelength");
    ParticleData p = Impl::fillBox(r, scene, keys.spacing, rho, 0.0, {0.0, 0.0, 0.0});
    applyProfile(p, scene, keys.spacing, keys.pressure,
                 [&](double x, double y, double& rho_y, double(&v)[2]) {
                     // v_x ramps linearly from v_out to v_in over [y_int - d, y_int + d] at both
                     // interfaces.
                     const double y1 = 0.25 * Ly, y2 = 0.75 * Ly;
                     const double s = y < 0.5 * Ly ? (y - y1) / d : (y2 - y) / d;
                     const double ramp = s <= -1.0 ? 0.0 : (s >= 1.0 ? 1.0 : 0.5 * (s + 1.0));
                     rho_y = rho;
                     v[0] = v_out + (v_in - v_out) * ramp;
                     const double e1 = (y - y1) / d, e2 = (y - y2) / d;
                     v[1] = A * std::sin(2.0 * kPi * x / lambda) *
                            (std::exp(-e1 * e1 / 32.0) + std::exp(-e2 * e2 / 32.0));
                 });
    return p;
}

ParticleData generateMcNally(io::SectionReader& r, const SceneOptions& scene) {
    const auto keys = readFlowKeys(r, scene, 2.5);
    const double rho_1 = r.get("outer_density", 1.0), rho_2 = r.get("inner_density", 2.0);
    if (!(rho_1 > 0.0 && rho_2 > 0.0))
        r.fail("outer_density", "positive densities");
    const double U_1 = r.get("outer_velocity", 0.5), U_2 = r.get("inner_velocity", -0.5);
    const double Ly = scene.box[1];
    const double L = r.get("smoothing", 0.025 * Ly);
    if (!(L > 0.0))
        r.fail("smoothing", "a positive length (L of McNally et al. 2012 eq. 1-4)");
    const double A = r.get("amplitude", 0.01);
    const double lambda = r.get("wavelength", 0.5 * scene.box[0]);
    if (!(lambda > 0.0))
        r.fail("wavelength", "a positive wavelength");
    ParticleData p = Impl::fillBox(r, scene, keys.spacing, 1.0, 0.0, {0.0, 0.0, 0.0});
    const double rho_m = 0.5 * (rho_1 - rho_2), U_m = 0.5 * (U_1 - U_2);
    applyProfile(p, scene, keys.spacing, keys.pressure,
                 [&](double x, double y, double& rho, double(&v)[2]) {
                     // McNally et al. (2012) eq. 1-4, in units of L_y.
                     const double y1 = 0.25 * Ly, y2 = 0.75 * Ly;
                     double f, outer;
                     if (y < y1) {
                         f = std::exp((y - y1) / L), outer = 1.0;
                     } else if (y < 0.5 * Ly) {
                         f = std::exp((y1 - y) / L), outer = 0.0;
                     } else if (y < y2) {
                         f = std::exp((y - y2) / L), outer = 0.0;
                     } else {
                         f = std::exp((y2 - y) / L), outer = 1.0;
                     }
                     rho = outer > 0.0 ? rho_1 - rho_m * f : rho_2 + rho_m * f;
                     v[0] = outer > 0.0 ? U_1 - U_m * f : U_2 + U_m * f;
                     v[1] = A * std::sin(2.0 * kPi * x / lambda);
                 });
    return p;
}

ParticleData generateShearWave(io::SectionReader& r, const SceneOptions& scene) {
    const auto keys = readFlowKeys(r, scene, 1.0);
    const double rho = r.get("density", 1.0);
    if (!(rho > 0.0))
        r.fail("density", "a positive density");
    const double A = r.get("amplitude", 1e-2);
    const int mode = r.get("mode", 1);
    if (mode < 1)
        r.fail("mode", "a whole number of wavelengths along y (>= 1)");
    const double k = 2.0 * kPi * mode / scene.box[1];
    ParticleData p = Impl::fillBox(r, scene, keys.spacing, rho, 0.0, {0.0, 0.0, 0.0});
    applyProfile(p, scene, keys.spacing, keys.pressure,
                 [&](double, double y, double& rho_y, double(&v)[2]) {
                     rho_y = rho;
                     v[0] = A * std::sin(k * y);
                     v[1] = 0.0;
                 });
    return p;
}

} // namespace billow::scenes
