//! \brief Geometry of one particle pair, computed once by the neighbour driver for every pass.
#pragma once

#include "linalg/Vec.hpp"

namespace billow::kernels {

//! Separation of particles i and j: dx = x_i - x_j, r2 = |dx|^2, r = |dx|.
template <int Dim>
struct PairGeometry {
    Vec<Dim> dx; //!< x_i - x_j
    double r2;   //!< squared distance
    double r;    //!< distance
};

} // namespace billow::kernels
