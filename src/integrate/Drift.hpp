//! \brief The free drift x += v dt of the locals (a free-streaming step; the integrator's own
//! drift also predicts v and the thermal variable, src/integrate/KickDriftKick.cpp).
#pragma once

#include "core/ParticleSet.hpp"

namespace billow {

//! x += v dt for the locals of `particles`.
template <int Dim>
void drift(ParticleSet<Dim>& particles, double dt) {
    const auto x = particles.x;
    const auto v = particles.v;
    Kokkos::parallel_for(
        "billow::Drift::drift", Kokkos::RangePolicy<ExecSpace>(0, particles.nLocal()),
        KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d)
                x(i, d) += v(i, d) * dt;
        });
    ExecSpace().fence();
}

} // namespace billow
