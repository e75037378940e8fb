//! \brief Shared pieces of the lattice generators: cell counts that must tile a length, blocks
//! of cell-centred particles, and a platform-independent counter-based random stream.
#pragma once

#include "core/ParticleData.hpp"
#include "io/Deck.hpp"
#include "scenes/SceneOptions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace billow::scenes::Impl {

//! A number for messages, with up to 10 significant digits ("0.3", not "0.300000").
inline std::string formatNumber(double x) {
    std::ostringstream out;
    out.precision(10);
    out << x;
    return out.str();
}

//! The number of cells of width `spacing` that tile `length` exactly; fails on `key` otherwise.
//! The `spacing` (required, > 0) and `density` (default 1, > 0) keys of a lattice generator.
struct LatticeKeys {
    double spacing; //!< lattice spacing
    double density; //!< mass density
};

//! Reads and checks the keys every lattice generator shares.
inline LatticeKeys readLatticeKeys(io::SectionReader& r) {
    LatticeKeys k{r.require<double>("spacing"), 0.0};
    if (!(k.spacing > 0.0))
        r.fail("spacing", "a positive length");
    k.density = r.get("density", 1.0);
    if (!(k.density > 0.0))
        r.fail("density", "a positive density");
    return k;
}

inline long cellsAlong(const io::SectionReader& r, const std::string& key, double length,
                       double spacing, const std::string& what) {
    const double count = length / spacing;
    const long cells = std::lround(count);
    if (cells < 1 || std::abs(count - static_cast<double>(cells)) > 1e-9 * count)
        r.fail(key, "a spacing that divides " + what + " (length " + formatNumber(length) +
                        ", spacing " + formatNumber(spacing) + ")");
    return cells;
}

//! Appends a block of cells[0] x cells[1] x cells[2] cells of size `cell` whose lower corner
//! is `origin`, one particle of mass `mass`, energy `u` and velocity `v` at each cell centre;
//! x varies fastest. Unused dimensions take one cell of size 0 (coordinate origin, velocity 0).
//! Ids are left for the caller (numberParticles).
inline void appendBlock(ParticleData& p, const std::array<double, 3>& origin,
                        const std::array<double, 3>& cell, const std::array<long, 3>& cells,
                        double mass, double u, const std::array<double, 3>& v) {
    const std::size_t n = static_cast<std::size_t>(cells[0] * cells[1] * cells[2]);
    p.coordinates.reserve(p.coordinates.size() + 3 * n);
    for (long c2 = 0; c2 < cells[2]; ++c2)
        for (long c1 = 0; c1 < cells[1]; ++c1)
            for (long c0 = 0; c0 < cells[0]; ++c0) {
                const long c[3] = {c0, c1, c2};
                for (int d = 0; d < 3; ++d) {
                    p.coordinates.push_back(origin[d] + (c[d] + 0.5) * cell[d]);
                    p.velocities.push_back(v[d]);
                }
                p.masses.push_back(mass);
                p.internal_energy.push_back(u);
            }
}

//! Fills the slab y in [y0, y1) of the box with cell-centred particles of mass `mass` at
//! density ~rho: counts across the slab are rounded to tile it, the y cell absorbs the rounding
//! so the cell volume stays mass / rho, and the y count is rounded last. Returns the realised
//! density mass / cell volume (the caller checks it); energies and velocities are set later.
inline double appendSlab(ParticleData& p, const std::vector<double>& box, int dim, double y0,
                         double y1, double rho, double mass) {
    const double spacing = std::pow(mass / rho, 1.0 / dim);
    std::array<long, 3> cells = {1, 1, 1};
    std::array<double, 3> cell = {0.0, 0.0, 0.0};
    double transverse = 1.0;
    for (int d = 0; d < dim; ++d) {
        if (d == 1)
            continue;
        cells[d] = std::max(1L, std::lround(box[d] / spacing));
        cell[d] = box[d] / static_cast<double>(cells[d]);
        transverse *= cell[d];
    }
    cells[1] = std::max(1L, std::lround((y1 - y0) * rho * transverse / mass));
    cell[1] = (y1 - y0) / static_cast<double>(cells[1]);
    appendBlock(p, {0.0, y0, 0.0}, cell, cells, mass, 0.0, {0.0, 0.0, 0.0});
    return mass / (cell[1] * transverse);
}

//! Gives the particles the ids 1..N in their order.
inline void numberParticles(ParticleData& p) {
    p.ids.resize(p.size());
    for (std::size_t k = 0; k < p.size(); ++k)
        p.ids[k] = static_cast<std::int64_t>(k + 1);
}

//! The whole box of `scene` as one lattice of `spacing` (which must divide every box length,
//! else the `spacing` key fails), particles of density `rho`, energy `u` and velocity `v`,
//! with ids 1..N.
inline ParticleData fillBox(const io::SectionReader& r, const SceneOptions& scene, double spacing,
                            double rho, double u, const std::array<double, 3>& v) {
    const int dim = scene.dimension;
    std::array<long, 3> cells = {1, 1, 1};
    std::array<double, 3> cell = {0.0, 0.0, 0.0};
    for (int d = 0; d < dim; ++d) {
        cells[d] = cellsAlong(r, "spacing", scene.box[d], spacing,
                              "the box length along dimension " + std::to_string(d));
        cell[d] = spacing;
    }
    ParticleData p;
    p.dimension = dim;
    p.box = scene.box;
    appendBlock(p, {0.0, 0.0, 0.0}, cell, cells, rho * std::pow(spacing, dim), u, v);
    numberParticles(p);
    return p;
}

//! The `counter`-th output (from 0) of splitmix64 seeded with `seed` (Steele, Lea & Flood 2014):
//! counter-based, so every particle draws its numbers independently of thread order and of the
//! platform's <random>.
inline std::uint64_t splitmix64(std::uint64_t seed, std::uint64_t counter) {
    std::uint64_t z = seed + (counter + 1) * 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

//! A uniform double in [0, 1) from the top 53 bits of splitmix64(seed, counter).
inline double uniform01(std::uint64_t seed, std::uint64_t counter) {
    return static_cast<double>(splitmix64(seed, counter) >> 11) * 0x1.0p-53;
}

} // namespace billow::scenes::Impl
