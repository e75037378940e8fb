//! \brief Fixed-size vector of Dim doubles, usable in device code.
#pragma once

#include "Macros.hpp"

namespace billow::kernels {

//! A point or displacement in Dim dimensions; plain aggregate so it lives in registers.
template <int Dim>
struct Vec {
    double c[Dim]; //!< components

    //! Component access.
    BILLOW_FUNCTION double& operator[](int d) { return c[d]; }
    //! Component access.
    BILLOW_FUNCTION double operator[](int d) const { return c[d]; }
};

//! Dot product.
template <int Dim>
BILLOW_FUNCTION double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
    double s = 0.0;
    for (int d = 0; d < Dim; ++d)
        s += a[d] * b[d];
    return s;
}

//! Squared Euclidean norm.
template <int Dim>
BILLOW_FUNCTION double norm2(const Vec<Dim>& a) {
    return dot(a, a);
}

} // namespace billow::kernels
