//! \brief The simulation box [0, L) in each dimension, periodic or open.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"
#include "linalg/Vec.hpp"

namespace billow {

//! Axis-aligned box [0, L_d) per dimension; copied by value into kernels.
template <int Dim>
struct Box {
    kernels::Vec<Dim> length; //!< L_d, one per dimension
    bool periodic = true;     //!< periodic in every dimension, or open

    //! Maps a coordinate back into [0, L) along dimension d (periodic boxes only).
    KOKKOS_INLINE_FUNCTION double wrap(double x, int d) const {
        const double L = length[d];
        x -= L * math::floor(x / L);
        // floor() can leave x == L for x just below 0 in floating point.
        return x >= L ? x - L : x;
    }

    //! Box volume (length, area or volume by dimension).
    KOKKOS_INLINE_FUNCTION double volume() const {
        double v = 1.0;
        for (int d = 0; d < Dim; ++d)
            v *= length[d];
        return v;
    }
};

} // namespace billow
