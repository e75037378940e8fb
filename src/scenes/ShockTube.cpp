//! \brief The shock-tube scene: a Riemann problem along x (Sod 1978 by default) in 1D, 2D or 3D,
//! two equal-mass lattices meeting at the interface.
//!
//! The left state fills [0, interface) and the right state [interface, L_x), each with whole
//! cells; a periodic box has a second interface at x = 0 = L_x (SWIFT's periodic Sod tube).
#include "scenes/Generators.hpp"
#include "scenes/LatticeBlock.hpp"

#include <algorithm>
#include <cmath>

namespace billow::scenes {

namespace {

//! One side of the Riemann problem.
struct State {
    double density;  //!< mass density
    double pressure; //!< thermal pressure
    double velocity; //!< x-velocity
};

//! Reads `key: {density, pressure, velocity}` with `fallback` as the defaults.
State readState(io::SectionReader& r, const std::string& key, const State& fallback) {
    io::SectionReader s = r.section(key);
    State state;
    state.density = s.get("density", fallback.density);
    if (!(state.density > 0.0))
        s.fail("density", "a positive density");
    state.pressure = s.get("pressure", fallback.pressure);
    if (!(state.pressure >= 0.0))
        s.fail("pressure", "a pressure >= 0");
    state.velocity = s.get("velocity", fallback.velocity);
    s.finish();
    return state;
}

} // namespace

ParticleData generateShockTube(io::SectionReader& r, const SceneOptions& scene) {
    const int dim = scene.dimension;
    const double Lx = scene.box[0];
    const double spacing = r.require<double>("spacing");
    if (!(spacing > 0.0))
        r.fail("spacing", "a positive length");
    const double interface = r.get("interface", 0.5 * Lx);
    if (!(interface > 0.0 && interface < Lx))
        r.fail("interface", "an x inside the box, 0 < interface < " + Impl::formatNumber(Lx));
    const State left = readState(r, "left", {1.0, 1.0, 0.0});
    const State right = readState(r, "right", {0.125, 0.1, 0.0});

    // Left: a cubic lattice of the given spacing filling [0, interface) x box exactly.
    std::array<long, 3> cells_L = {1, 1, 1};
    std::array<double, 3> cell_L = {0.0, 0.0, 0.0};
    cells_L[0] = Impl::cellsAlong(r, "spacing", interface, spacing,
                                  "the left region [0, interface) along x");
    cell_L[0] = spacing;
    for (int d = 1; d < dim; ++d) {
        cells_L[d] = Impl::cellsAlong(r, "spacing", scene.box[d], spacing,
                                      "the box length along dimension " + std::to_string(d));
        cell_L[d] = spacing;
    }
    const double mass = left.density * std::pow(spacing, dim);

    // Right: equal masses need spacing_R = spacing (rho_L / rho_R)^(1/d). Transverse counts are
    // rounded to tile the box, the x cell absorbs that so the cell volume stays m / rho_R, and
    // the x count is rounded last; the realised density must match rho_R to 1%.
    const double spacing_R = spacing * std::pow(left.density / right.density, 1.0 / dim);
    std::array<long, 3> cells_R = {1, 1, 1};
    std::array<double, 3> cell_R = {0.0, 0.0, 0.0};
    double transverse = 1.0;
    for (int d = 1; d < dim; ++d) {
        cells_R[d] = std::max(1L, std::lround(scene.box[d] / spacing_R));
        cell_R[d] = scene.box[d] / static_cast<double>(cells_R[d]);
        transverse *= cell_R[d];
    }
    const double length_R = Lx - interface;
    cells_R[0] = std::max(1L, std::lround(length_R * right.density * transverse / mass));
    cell_R[0] = length_R / static_cast<double>(cells_R[0]);
    const double rho_R = mass / (cell_R[0] * transverse);
    const double mismatch = std::abs(rho_R / right.density - 1.0);
    if (mismatch > 1e-2)
        r.fail("spacing", "a spacing whose right-state lattice (spacing (rho_L / rho_R)^(1/" +
                              std::to_string(dim) + ") = " + Impl::formatNumber(spacing_R) +
                              ") tiles [interface, L_x) with whole cells to 1% in density; the "
                              "nearest whole-cell lattice gives density " +
                              Impl::formatNumber(rho_R) + " instead of " +
                              Impl::formatNumber(right.density));
    // Exact up to round-off: keep the requested density (and so the exact u).
    const double rho_R_used = mismatch > 1e-9 ? rho_R : right.density;

    ParticleData p;
    p.dimension = dim;
    p.box = scene.box;
    const double gm1 = scene.gamma - 1.0;
    Impl::appendBlock(p, {0.0, 0.0, 0.0}, cell_L, cells_L, mass,
                      left.pressure / (gm1 * left.density), {left.velocity, 0.0, 0.0});
    Impl::appendBlock(p, {interface, 0.0, 0.0}, cell_R, cells_R, mass,
                      right.pressure / (gm1 * rho_R_used), {right.velocity, 0.0, 0.0});
    Impl::numberParticles(p);
    return p;
}

} // namespace billow::scenes
