//! \brief The effective face between two MFM particles: its position between them and its
//! area vector A_ij = V_i B_i (x_j - x_i) psi_j(x_i) + V_j B_j (x_j - x_i) psi_i(x_j)
//! (thesis eq. 1.85-1.86; Hopkins 2015 eq. 18), antisymmetric in (i, j).
#pragma once

#include "Macros.hpp"

namespace billow::kernels {

//! The face sits at x_i + f (x_j - x_i) with f = h_i / (h_i + h_j) (GIZMO's choice: the
//! midpoint for equal h, nearer the finer particle otherwise).
BILLOW_FUNCTION double faceFraction(double h_i, double h_j) {
    return h_i / (h_i + h_j);
}

//! A_ij of eq. 1.86 from dx_ij = x_j - x_i, with psi_j(x_i) = W(r, h_i) V_i and the volume
//! V_i = 1 / omega_i = m_i / rho_i, so each side weighs W V^2 (no division in the pair loop).
template <int Dim>
BILLOW_FUNCTION void faceArea(const double (&B_i)[Dim][Dim], double W_i, double V_i,
                              const double (&B_j)[Dim][Dim], double W_j, double V_j,
                              const double (&dx_ij)[Dim], double (&A)[Dim]) {
    const double w_i = W_i * (V_i * V_i), w_j = W_j * (V_j * V_j);
    for (int r = 0; r < Dim; ++r) {
        double s = 0.0;
        for (int c = 0; c < Dim; ++c)
            s += (w_i * B_i[r][c] + w_j * B_j[r][c]) * dx_ij[c];
        A[r] = s;
    }
}

} // namespace billow::kernels
