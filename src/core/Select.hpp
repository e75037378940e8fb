//! \brief Deterministic stream compaction: the indices in [0, n) that satisfy a predicate, in
//! increasing order (a prefix scan, so the result is the same on every back end).
#pragma once

#include "core/Types.hpp"

#include <string>

namespace billow {

//! Indices i in [0, n) with pred(i), ascending. `pred` is a device-callable functor.
template <class Pred>
IndexView<> selectIndices(const std::string& label, Index n, const Pred& pred) {
    Index count = 0;
    Kokkos::parallel_reduce(
        label + "::count", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, Index& c) { c += pred(i) ? 1 : 0; }, count);
    IndexView<> out(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), count);
    Kokkos::parallel_scan(
        label + "::fill", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, Index& offset, const bool final) {
            const bool keep = pred(i);
            if (final && keep)
                out(offset) = i;
            offset += keep ? 1 : 0;
        });
    return out;
}

//! The indices 0, 1, ..., n - 1 (every local particle as a row list).
inline IndexView<> allIndices(const std::string& label, Index n) {
    IndexView<> out(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n);
    Kokkos::parallel_for(
        label, Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const Index i) { out(i) = i; });
    return out;
}

//! Runs f(i) for every i in `rows`.
template <class F>
void forEachIndex(const std::string& label, const IndexView<>& rows, const F& f) {
    Kokkos::parallel_for(
        label, Kokkos::RangePolicy<ExecSpace>(0, static_cast<Index>(rows.extent(0))),
        KOKKOS_LAMBDA(const Index k) { f(rows(k)); });
}

} // namespace billow
