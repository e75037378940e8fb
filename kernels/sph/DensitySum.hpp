//! \brief Kernel-weighted density sum at fixed smoothing length, rho_i = sum_j m_j W(r_ij, h_i)
//! (thesis eq. 1.44, self term included), with the ideal-gas pressure P = (gamma - 1) rho u.
#pragma once

#include "Pair.hpp"

#include <Kokkos_Core.hpp>

namespace billow::kernels {

//! Gather pass over j within 2 h_i: writes rho_i and P_i.
template <class Kernel, class Mem>
struct DensitySumPass {
    static constexpr int Dim = Kernel::dim; //!< dimension
    using Scalars = Kokkos::View<double*, Mem>;

    Scalars m;    //!< masses (locals and ghosts)
    Scalars h;    //!< smoothing lengths (locals)
    Scalars u;    //!< specific internal energy (locals)
    Scalars rho;  //!< output density (locals)
    Scalars P;    //!< output pressure (locals)
    double gamma; //!< adiabatic index

    //! Per-particle accumulator, held in registers.
    struct Accumulator {
        double rho; //!< running density sum
    };

    //! Self contribution m_i W(0, h_i).
    KOKKOS_INLINE_FUNCTION void begin(int i, Accumulator& a) const {
        a.rho = m(i) * Kernel::W(0.0, h(i));
    }
    //! Adds m_j W(r_ij, h_i); W vanishes beyond the support, so list padding is harmless.
    KOKKOS_INLINE_FUNCTION void interact(int i, int j, const PairGeometry<Dim>& pair,
                                         Accumulator& a) const {
        a.rho += m(j) * Kernel::W(pair.r, h(i));
    }
    //! Stores rho_i and the equation of state.
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const {
        rho(i) = a.rho;
        P(i) = (gamma - 1.0) * a.rho * u(i);
    }
};

} // namespace billow::kernels
