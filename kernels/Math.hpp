//! \brief Device math functions under one name on every Kokkos version billow supports.
//!
//! Kokkos 3.4 has them in Kokkos::Experimental; Kokkos 3.7 moved them to Kokkos:: and 4.x
//! dropped the old names.
#pragma once

#include <Kokkos_Core.hpp>

namespace billow::math {
#if KOKKOS_VERSION >= 30700
using Kokkos::abs;
using Kokkos::cbrt;
using Kokkos::exp;
using Kokkos::floor;
using Kokkos::nearbyint;
using Kokkos::pow;
using Kokkos::sqrt;
#else
using Kokkos::Experimental::cbrt;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::fabs;
using Kokkos::Experimental::floor;
using Kokkos::Experimental::nearbyint;
using Kokkos::Experimental::pow;
using Kokkos::Experimental::sqrt;
//! |x| for doubles.
KOKKOS_INLINE_FUNCTION double abs(double x) {
    return fabs(x);
}
#endif
} // namespace billow::math
