//! \brief Small dense Dim x Dim matrices for device code: row-major arrays in the pass functors
//! and Views, Eigen fixed-size types for the algebra (Eigen's fixed-size inverse and determinant
//! are closed-form and device-callable; they pass nvcc's compile check).
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

namespace billow::kernels {

//! A Dim x Dim matrix as a plain aggregate (row-major), so it lives in registers.
template <int Dim>
struct SmallMatrix {
    double a[Dim][Dim]; //!< entries a[row][column]

    //! The zero matrix.
    BILLOW_FUNCTION static SmallMatrix zero() {
        SmallMatrix m;
        for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
                m.a[r][c] = 0.0;
        return m;
    }
};

//! Frobenius norm sqrt(sum a_rc^2).
template <int Dim>
BILLOW_FUNCTION double frobeniusNorm(const SmallMatrix<Dim>& m) {
    double s = 0.0;
    for (int r = 0; r < Dim; ++r)
        for (int c = 0; c < Dim; ++c)
            s += m.a[r][c] * m.a[r][c];
    return math::sqrt(s);
}

//! Inverse of `m` and its determinant (Eigen's closed-form cofactor inverse for Dim <= 3).
//! The inverse is meaningless when the determinant is zero or not finite.
template <int Dim>
struct Inverse {
    SmallMatrix<Dim> inverse; //!< m^-1
    double determinant;       //!< det m
};

//! Inverts `m` with Eigen's fixed-size path.
template <int Dim>
BILLOW_FUNCTION Inverse<Dim> invert(const SmallMatrix<Dim>& m) {
    using Matrix = Eigen::Matrix<double, Dim, Dim, Eigen::RowMajor>;
    const Eigen::Map<const Matrix> in(&m.a[0][0]);
    Inverse<Dim> out;
    out.determinant = in.determinant();
    Eigen::Map<Matrix>(&out.inverse.a[0][0]) = in.inverse();
    return out;
}

//! y = m x.
template <int Dim>
BILLOW_FUNCTION void multiply(const SmallMatrix<Dim>& m, const double (&x)[Dim], double (&y)[Dim]) {
    for (int r = 0; r < Dim; ++r) {
        double s = 0.0;
        for (int c = 0; c < Dim; ++c)
            s += m.a[r][c] * x[c];
        y[r] = s;
    }
}

} // namespace billow::kernels
