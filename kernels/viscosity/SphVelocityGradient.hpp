//! \brief The SPH velocity-gradient pass of the physical viscosity: dv_a / dx_b of thesis
//! eq. 4.22 (its trace is eq. 4.23), from which the force pass builds the stress of eq. 4.21.
#pragma once

#include "Pair.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Gather pass over j within 2 h_i: G_i,ab = (1 / rho_i) sum_j m_j (v_j - v_i)_a
//! (grad_i W_ij(h_i))_b. Reads only fields it never writes.
template <class Kernel, class Mem>
struct SphVelocityGradientPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;
    using Vectors = Kokkos::View<double* [Dim], Mem>;
    using Tensors = Kokkos::View<double* [Dim][Dim], Mem>;
    using Singles = Kokkos::View<float*, Mem>;

    Scalars m;      //!< masses (locals and ghosts)
    Vectors v;      //!< velocities (locals and ghosts)
    Scalars h;      //!< smoothing lengths (locals)
    Singles rho;    //!< densities (locals)
    Tensors grad_v; //!< output G_i (locals), in double: see Field::ViscousVelocityGradient

    //! Names each View's particle field (src/hydro/PassFields.hpp): `neighbours` for those read
    //! at j too, whose ghost rows the driver refreshes before the pass; `own` for those read or
    //! written at i only.
    template <class Fields>
    void bind(Fields& f) {
        f.neighbours(m, Fields::Mass);
        f.neighbours(v, Fields::Velocity);
        f.own(h, Fields::SmoothingLength);
        f.own(rho, Fields::Density);
        f.own(grad_v, Fields::ViscousVelocityGradient);
    }

    //! Per-particle sums, held in registers.
    struct Accumulator {
        double G[Dim][Dim]; //!< sum m_j (v_j - v_i)_a (grad W)_b
        double vi[Dim];     //!< v_i
        double inv_H_i;     //!< 1 / (2 h_i)
    };

    //! Loads i's state.
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        for (int d = 0; d < Dim; ++d) {
            a.vi[d] = v(i, d);
            for (int e = 0; e < Dim; ++e)
                a.G[d][e] = 0.0;
        }
        a.inv_H_i = Kernel::inverseSupport(h(i));
    }

    //! Pair terms of `L` neighbours at a time (the lane form of NeighborLoop.hpp): pairTerms
    //! fills lane l without a branch, so that the lanes vectorise, and addTerms adds lane l to
    //! the sums in list order: the same bits as interact, one pair at a time (which a GPU thread
    //! takes, skipping the list's padding).
    template <int L>
    struct Lanes {
        double G[Dim][Dim][L]; //!< m_j (v_j - v_i)_a (grad W)_b (+0 where j does not count)
    };

    //! Lane l: interact's terms, to the bit, where j is inside i's support at r > 0; +0
    //! elsewhere (u is clamped to 1 and the terms are chosen, so that a non-finite field of a
    //! padding j cannot reach the sums).
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator& a, const int j,
                                          const PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        const double u_ij = pair.r * a.inv_H_i;
        const bool counts = (pair.r > 0.0) & (u_ij < 1.0);
        const double dWdr = Kernel::dWdrInside(counts ? u_ij : 1.0, a.inv_H_i);
        const double F = m(j) * dWdr / (counts ? pair.r : 1.0);
        for (int d = 0; d < Dim; ++d) {
            const double dv = v(j, d) - a.vi[d];
            for (int e = 0; e < Dim; ++e)
                t.G[d][e][l] = counts ? F * dv * pair.dx[e] : 0.0;
        }
    }

    //! Adds lane l to the sums; a lane that does not count adds +0, which leaves them as they
    //! were.
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        for (int d = 0; d < Dim; ++d)
            for (int e = 0; e < Dim; ++e)
                a.G[d][e] += t.G[d][e][l];
    }

    //! Adds particle j; dW/dr vanishes beyond i's support, so list padding is harmless.
    KOKKOS_INLINE_FUNCTION void interact(int i, int j, const PairGeometry<Dim>& pair,
                                         Accumulator& a) const {
        (void)i;
        if (!(pair.r > 0.0))
            return;
        // grad_i W_ij = dW/dr (x_i - x_j) / r.
        if (pair.r * a.inv_H_i >= 1.0) // beyond i's support: the list's padding
            return;
        const double F = m(j) * Kernel::dWdrAt(pair.r, a.inv_H_i) / pair.r;
        for (int d = 0; d < Dim; ++d) {
            const double dv = v(j, d) - a.vi[d];
            for (int e = 0; e < Dim; ++e)
                a.G[d][e] += F * dv * pair.dx[e];
        }
    }

    //! Stores G_i.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        const double inv_rho = 1.0 / rho(i);
        for (int d = 0; d < Dim; ++d)
            for (int e = 0; e < Dim; ++e)
                grad_v(i, d, e) = a.G[d][e] * inv_rho;
    }
};

} // namespace billow::kernels
