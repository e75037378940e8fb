//! \brief Reconstruction of the primitives to an MFM face from the limited gradients (thesis
//! section 2.4.3), and GIZMO's pairwise limiter of the face values (Hopkins 2015, appendix B,
//! eq. B2-B3), which keeps each side's value near the interval spanned by the pair.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! phi_i + grad phi_i . s, with s the offset of the face from x_i.
template <int Dim>
BILLOW_FUNCTION double reconstruct(double phi_i, const double (&grad)[Dim],
                                   const double (&s)[Dim]) {
    double phi = phi_i;
    for (int d = 0; d < Dim; ++d)
        phi += grad[d] * s[d];
    return phi;
}

//! Hopkins (2015) eq. B2-B3: the face value phi_face on i's side, given phi_i, phi_j and the
//! face's fraction f = |x_face - x_i| / |x_j - x_i|. The value may pass the linear interpolant
//! phi_i + f (phi_j - phi_i) by at most psi2 |phi_i - phi_j| and the pair's range by psi1 of it
//! (without changing sign: a positive quantity stays positive).
BILLOW_FUNCTION double pairwiseLimit(double phi_face, double phi_i, double phi_j, double f,
                                     double psi1, double psi2) {
    // Every case computed and one selected, without a branch, so that a loop over faces
    // vectorises (kernels/mfm/Flux.hpp); the equal case's NaNs (0 / 0) are never selected.
    const double diff = math::abs(phi_i - phi_j);
    const double d1 = psi1 * diff, d2 = psi2 * diff;
    const double mean = phi_i + f * (phi_j - phi_i);
    const double lo = phi_i < phi_j ? phi_i : phi_j, hi = phi_i < phi_j ? phi_j : phi_i;
    // Beyond the range by d1, unless that crosses zero: then shrink towards zero instead.
    const double below = (lo - d1) * lo > 0.0 ? lo - d1 : lo / (1.0 + d1 / math::abs(lo));
    const double above = (hi + d1) * hi > 0.0 ? hi + d1 : hi / (1.0 + d1 / math::abs(hi));
    const double capped = mean + d2 < phi_face ? mean + d2 : phi_face;
    const double rising = below > capped ? below : capped;
    const double floored = mean - d2 > phi_face ? mean - d2 : phi_face;
    const double falling = above < floored ? above : floored;
    const double limited = phi_i < phi_j ? rising : falling;
    return phi_i == phi_j ? phi_i : limited;
}

} // namespace billow::kernels
