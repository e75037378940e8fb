//! \brief Copies one particle's entry between rows of a View of rank 1, 2 or 3 (device code).
//!
//! Overloads rather than `if constexpr` inside lambdas: nvcc rejects extended lambdas that
//! first capture a variable inside a constexpr-if branch.
#pragma once

#include "core/Types.hpp"

#include <type_traits>

namespace billow::Impl {

//! dst(a) = src(b) for one value per particle.
template <class Dst, class Src>
KOKKOS_INLINE_FUNCTION std::enable_if_t<Dst::rank == 1> copyRow(const Dst& dst, Index a,
                                                                const Src& src, Index b) {
    dst(a) = src(b);
}

//! dst(a, :) = src(b, :) for a vector per particle.
template <class Dst, class Src>
KOKKOS_INLINE_FUNCTION std::enable_if_t<Dst::rank == 2> copyRow(const Dst& dst, Index a,
                                                                const Src& src, Index b) {
    for (std::size_t d = 0; d < dst.extent(1); ++d)
        dst(a, d) = src(b, d);
}

//! dst(a, :, :) = src(b, :, :) for a matrix per particle.
template <class Dst, class Src>
KOKKOS_INLINE_FUNCTION std::enable_if_t<Dst::rank == 3> copyRow(const Dst& dst, Index a,
                                                                const Src& src, Index b) {
    for (std::size_t d = 0; d < dst.extent(1); ++d)
        for (std::size_t e = 0; e < dst.extent(2); ++e)
            dst(a, d, e) = src(b, d, e);
}

} // namespace billow::Impl
