//! \brief Sends rows of particle Views to other ranks: pack into a flat buffer, exchange the
//! bytes (staged through the host), unpack. Shared by the halo (ghost copies) and migration.
#pragma once

#include "comm/Communicator.hpp"
#include "core/Types.hpp"

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace billow::Impl {

//! Values per particle of a View of rank 1, 2 or 3.
template <class View>
std::size_t valuesPerRow(const View& view) {
    if constexpr (View::rank == 1)
        return 1;
    else if constexpr (View::rank == 2)
        return view.extent(1);
    else
        return view.extent(1) * view.extent(2);
}

// Overloads rather than `if constexpr` inside lambdas (see CopyRow.hpp).
template <class Buf, class View>
KOKKOS_INLINE_FUNCTION std::enable_if_t<View::rank == 1> packRow(const Buf& buf, std::size_t at,
                                                                 const View& view, Index i) {
    buf(at) = view(i);
}
template <class Buf, class View>
KOKKOS_INLINE_FUNCTION std::enable_if_t<View::rank == 2> packRow(const Buf& buf, std::size_t at,
                                                                 const View& view, Index i) {
    for (std::size_t d = 0; d < view.extent(1); ++d)
        buf(at + d) = view(i, d);
}
template <class Buf, class View>
KOKKOS_INLINE_FUNCTION std::enable_if_t<View::rank == 3> packRow(const Buf& buf, std::size_t at,
                                                                 const View& view, Index i) {
    for (std::size_t d = 0; d < view.extent(1); ++d)
        for (std::size_t e = 0; e < view.extent(2); ++e)
            buf(at + d * view.extent(2) + e) = view(i, d, e);
}
template <class View, class Buf>
KOKKOS_INLINE_FUNCTION std::enable_if_t<View::rank == 1> unpackRow(const View& view, Index i,
                                                                   const Buf& buf, std::size_t at) {
    view(i) = buf(at);
}
template <class View, class Buf>
KOKKOS_INLINE_FUNCTION std::enable_if_t<View::rank == 2> unpackRow(const View& view, Index i,
                                                                   const Buf& buf, std::size_t at) {
    for (std::size_t d = 0; d < view.extent(1); ++d)
        view(i, d) = buf(at + d);
}
template <class View, class Buf>
KOKKOS_INLINE_FUNCTION std::enable_if_t<View::rank == 3> unpackRow(const View& view, Index i,
                                                                   const Buf& buf, std::size_t at) {
    for (std::size_t d = 0; d < view.extent(1); ++d)
        for (std::size_t e = 0; e < view.extent(2); ++e)
            view(i, d, e) = buf(at + d * view.extent(2) + e);
}

//! A device copy of host indices (the rows a host-side plan picked).
inline IndexView<> indicesToDevice(const std::vector<Index>& rows, const char* label) {
    IndexView<> out(std::string(label), rows.size());
    const auto host = Kokkos::create_mirror_view(out);
    for (std::size_t k = 0; k < rows.size(); ++k)
        host(k) = rows[k];
    Kokkos::deep_copy(out, host);
    return out;
}

//! A flat device buffer of a View's value type.
template <class View>
using RowBuffer = Kokkos::View<typename View::non_const_value_type*, MemSpace>;

//! Rows `rows` of `view`, flattened: row k occupies [k E, (k + 1) E) for E values per row.
template <class View>
RowBuffer<View> packRows(const View& view, const IndexView<>& rows) {
    const std::size_t per_row = valuesPerRow(view);
    RowBuffer<View> buf(Kokkos::view_alloc("billow::Comm::send", Kokkos::WithoutInitializing),
                        rows.extent(0) * per_row);
    Kokkos::parallel_for(
        "billow::Comm::pack", Kokkos::RangePolicy<ExecSpace>(0, rows.extent(0)),
        KOKKOS_LAMBDA(const Index k) { packRow(buf, k * per_row, view, rows(k)); });
    return buf;
}

//! view rows [first, first + n) = the n rows of `buf`.
template <class View>
void unpackRows(const View& view, Index first, const RowBuffer<View>& buf) {
    const std::size_t per_row = valuesPerRow(view);
    const Index n = per_row > 0 ? static_cast<Index>(buf.extent(0) / per_row) : 0;
    Kokkos::parallel_for(
        "billow::Comm::unpack", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index k) { unpackRow(view, first + k, buf, k * per_row); });
}

//! view rows first + slots(k) = row k of `buf`.
template <class View>
void unpackRowsAt(const View& view, Index first, const IndexView<>& slots,
                  const RowBuffer<View>& buf) {
    const std::size_t per_row = valuesPerRow(view);
    Kokkos::parallel_for(
        "billow::Comm::unpackAt", Kokkos::RangePolicy<ExecSpace>(0, slots.extent(0)),
        KOKKOS_LAMBDA(const Index k) { unpackRow(view, first + slots(k), buf, k * per_row); });
}

//! Exchanges packed rows: `send` holds `rows_to[r]` rows for each rank r in rank order; the
//! result holds `rows_from[r]` rows from each rank, in rank order. Staged through host memory
//! (no GPU-aware MPI assumed).
template <class View>
RowBuffer<View> exchangeRows(const Communicator& comm, const RowBuffer<View>& send,
                             std::size_t per_row, const std::vector<std::size_t>& rows_to,
                             const std::vector<std::size_t>& rows_from) {
    using T = typename View::non_const_value_type;
    const std::size_t row_bytes = per_row * sizeof(T);
    std::vector<std::size_t> bytes_to(rows_to.size()), bytes_from(rows_from.size());
    for (std::size_t r = 0; r < rows_to.size(); ++r)
        bytes_to[r] = rows_to[r] * row_bytes;
    for (std::size_t r = 0; r < rows_from.size(); ++r)
        bytes_from[r] = rows_from[r] * row_bytes;
    const auto host_send = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), send);
    std::vector<char> out(host_send.extent(0) * sizeof(T));
    if (!out.empty())
        std::memcpy(out.data(), host_send.data(), out.size());
    const std::vector<char> in = comm.exchangeKnown(out, bytes_to, bytes_from);
    std::size_t n_from = 0;
    for (const std::size_t r : rows_from)
        n_from += r;
    RowBuffer<View> recv(Kokkos::view_alloc("billow::Comm::recv", Kokkos::WithoutInitializing),
                         n_from * per_row);
    auto host_recv = Kokkos::create_mirror_view(recv);
    if (!in.empty())
        std::memcpy(host_recv.data(), in.data(), in.size());
    Kokkos::deep_copy(recv, host_recv);
    return recv;
}

} // namespace billow::Impl
