//! \brief Particle sets for neighbour and halo tests: random or lattice positions, mixed h.
#pragma once

#include "core/ParticleSet.hpp"

#include <random>

namespace billow::test {

//! How positions are laid out.
enum class Layout { Random, Lattice };

//! `n` particles in [0, L)^Dim with smoothing lengths in [h_min, h_max] (seeded, reproducible),
//! allocating `fields`, of which `ghost_fields` with ghost rows.
template <int Dim>
ParticleSet<Dim> makeParticles(Index n, double L, double h_min, double h_max, Layout layout,
                               unsigned seed, FieldMask fields = kCoreFields,
                               FieldMask ghost_fields = kAllFields) {
    ParticleSet<Dim> p(n, fields, ghost_fields);
    auto x = Kokkos::create_mirror_view(p.x);
    auto h = Kokkos::create_mirror_view(p.h);
    auto id = Kokkos::create_mirror_view(p.id);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int side = static_cast<int>(std::ceil(std::pow(n, 1.0 / Dim)));
    for (Index i = 0; i < n; ++i) {
        Index rest = i;
        for (int d = 0; d < Dim; ++d) {
            if (layout == Layout::Random) {
                x(i, d) = L * unit(rng);
            } else {
                x(i, d) = (rest % side + 0.5) * L / side;
                rest /= side;
            }
        }
        h(i) = h_min + (h_max - h_min) * unit(rng);
        id(i) = i + 1;
    }
    Kokkos::deep_copy(p.x, x);
    Kokkos::deep_copy(p.h, h);
    Kokkos::deep_copy(p.id, id);
    return p;
}

} // namespace billow::test
