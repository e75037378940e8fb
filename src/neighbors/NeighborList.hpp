//! \brief Full (gather-form) neighbour lists built from a cell sort, stored as indices or as
//! one bit per stencil candidate.
//!
//! Every local particle i gets all j != i (locals and ghosts) that satisfy the criterion, in
//! stencil cell order, then cell order (particle ID order within a cell): the same on every
//! back end and rank count. The build always makes the bit form: it keeps the cell order of
//! all particles, and row i holds one bit per candidate of its stencil (the particles of the
//! cells within reach of i's cell), set where the candidate is a neighbour. At two cells per
//! radius the stencil holds ~3.7 candidates per listed pair, so a row takes about a ninth of
//! the memory of 32-bit indices; decoding it costs the pair loops time (docs/performance.md).
//! NeighborStorage::Indices expands the bits into compressed rows of indices once per build.
//! Both forms visit the same pairs in the same order, so a run gives the same bits with either.
#pragma once

#include "Macros.hpp"
#include "core/Scan.hpp"
#include "core/Types.hpp"
#include "neighbors/Bits.hpp"
#include "neighbors/CellSort.hpp"

#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace billow {

//! Which pairs a list holds, given a search radius R per particle.
enum class NeighborCriterion {
    Gather,   //!< r_ij < R_i (density-like passes: i's own support)
    Symmetric //!< r_ij < max(R_i, R_j) (force-like passes: either support)
};

//! How a list keeps its rows (deck key hydro.neighbour_list).
enum class NeighborStorage {
    Indices, //!< 32-bit indices in compressed rows: the faster pair loops on CPUs
    Bits     //!< a bit per stencil candidate: a list of ~1/7 the bytes, slower pair loops
};

//! Neighbours of particles [0, n_query), in one of the two forms of NeighborStorage.
template <int Dim, class Space = ExecSpace>
struct NeighborList {
    using Mem = typename Space::memory_space;
    NeighborStorage storage = NeighborStorage::Indices; //!< which of the views below hold rows
    Index n_query = 0;                                  //!< number of rows
    std::size_t n_pairs = 0;                            //!< entries over all rows

    // Indices: row i is neighbors[offsets(i), offsets(i+1)).
    Kokkos::View<std::size_t*, Mem> offsets; //!< size n_query+1
    Kokkos::View<Index*, Mem> neighbors;     //!< neighbour indices, row by row

    CellGrid<Dim> grid{}; //!< the grid of the build: where it wraps, pairs are nearest images

    // Bits: row i is bits [0, 64 (row_words(i+1) - row_words(i))) of words from row_words(i)
    // on; bit t is set when the t-th candidate of its stencil is a neighbour.
    Kokkos::View<Index*, Mem> cell_offsets;    //!< cell c: places [cell_offsets(c), (c+1))
    Kokkos::View<Index*, Mem> sorted;          //!< the particle at each place of the cell order
    Kokkos::View<int*, Mem> row_cell;          //!< cell of row i at the build
    Kokkos::View<std::size_t*, Mem> row_words; //!< size n_query+1
    Kokkos::View<std::uint64_t*, Mem> words;   //!< the rows' bits

    //! Number of stored pairs.
    std::size_t pairs() const { return n_pairs; }
    //! Bytes the list keeps allocated.
    std::size_t bytes() const {
        return offsets.span() * sizeof(std::size_t) + neighbors.span() * sizeof(Index) +
               cell_offsets.span() * sizeof(Index) + sorted.span() * sizeof(Index) +
               row_cell.span() * sizeof(int) + row_words.span() * sizeof(std::size_t) +
               words.span() * sizeof(std::uint64_t);
    }
};

namespace Impl {

//! Decodes one row of a bit-form list, in list order, a batch of indices at a time (an
//! index-form list's cursor is empty). "Stencil row" here is an x-row of cells of the row's
//! stencil, a contiguous range of the cell order.
template <int Dim, class Space>
struct ListCursor {
    const Index* cell_offsets;       //!< the list's cell offsets
    const Index* sorted;             //!< its cell order
    const std::uint64_t* words;      //!< the row's words
    std::size_t n_words = 0;         //!< how many
    std::size_t w = 0;               //!< the next word to decode
    CellGrid<Dim> grid;              //!< the list's grid
    StencilRows<Dim> stencil;        //!< the stencil row of the next set bit (or an earlier one)
    std::size_t stencil_row_end = 0; //!< one past that stencil row's last bit
    std::ptrdiff_t shift = 0;        //!< its bit t is place t + shift of the cell order

    KOKKOS_INLINE_FUNCTION ListCursor(const NeighborList<Dim, Space>& list, const Index i)
        : cell_offsets(list.cell_offsets.data()), sorted(list.sorted.data()),
          words(list.words.data()), grid(list.grid) {
        if (list.storage != NeighborStorage::Bits)
            return;
        words += list.row_words(i);
        n_words = list.row_words(i + 1) - list.row_words(i);
        stencil = StencilRows<Dim>(grid, list.row_cell(i));
        enterStencilRow(0);
    }

    //! Makes the current stencil row start at bit `begin`.
    KOKKOS_INLINE_FUNCTION void enterStencilRow(const std::size_t begin) {
        const int first = stencil.firstCell(grid);
        const Index place = cell_offsets[first];
        stencil_row_end = begin + (cell_offsets[first + stencil.rowCells()] - place);
        shift = static_cast<std::ptrdiff_t>(place) - static_cast<std::ptrdiff_t>(begin);
    }

    //! Decodes whole words into `batch` while it has room for one more (64 entries); returns
    //! how many it wrote (0 once the row is done). Kept out of line: inlined into the pair
    //! loop's function, its state would compete with the pass' accumulators for registers.
    template <int Capacity>
    BILLOW_NOINLINE_FUNCTION int fill(Index* batch) {
        Index* out = batch;
        for (; w < n_words && out - batch <= Capacity - 64; ++w) {
            std::uint64_t bits = words[w];
            const std::size_t word_begin = 64 * w;
            while (bits != 0) {
                const std::size_t t = word_begin + lowestSetBit(bits);
                bits &= bits - 1;
                // A set bit lies inside the stencil, so its rows never run out here.
                while (t >= stencil_row_end) {
                    stencil.next();
                    enterStencilRow(stencil_row_end);
                }
                *out++ = sorted[static_cast<std::ptrdiff_t>(t) + shift];
            }
        }
        return static_cast<int>(out - batch);
    }
};

} // namespace Impl

//! Calls visit_span(row, n) for consecutive runs row[0, n) of the neighbours of row i, in list
//! order: an index row is one run, a bit-form row is decoded into a batch of indices at a time.
//! Visiting a decoded batch in the same loop as an index row keeps the decoder's state and its
//! mispredicted branches (a word's last bit, a stencil row's end) apart from the pair loop:
//! interleaved, they would cost it its registers and the pair work in flight. Always inlined:
//! called, the pass' accumulator would live in memory, behind the visitor's reference. The
//! form is a run-time choice, one predictable branch per row: as a template parameter it
//! would double every pass' instantiations for a knob that changes no result.
template <int Dim, class Space, class VisitSpan>
KOKKOS_FORCEINLINE_FUNCTION void forEachListedRun(const NeighborList<Dim, Space>& list,
                                                  const Index i, const VisitSpan& visit_span) {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
    constexpr int kBatch = 64; // a word at a time: a device thread's local memory is slow
#else
    constexpr int kBatch = 512; // a row of up to ~450 neighbours in one batch
#endif
    const bool bits = list.storage == NeighborStorage::Bits;
    Impl::ListCursor<Dim, Space> cursor(list, i);
    Index batch[kBatch];
    const Index* row = batch;
    int n;
    if (bits) {
        n = cursor.template fill<kBatch>(batch);
    } else {
        row = list.neighbors.data() + list.offsets(i);
        n = static_cast<int>(list.offsets(i + 1) - list.offsets(i));
    }
    while (n > 0) {
        visit_span(row, n);
        row = batch;
        n = bits ? cursor.template fill<kBatch>(batch) : 0;
    }
}

//! Calls visit(j) for each neighbour j of row i, in list order.
template <int Dim, class Space, class Visit>
KOKKOS_FORCEINLINE_FUNCTION void forEachListed(const NeighborList<Dim, Space>& list, const Index i,
                                               const Visit& visit) {
    forEachListedRun(list, i, [&](const Index* row, const int n) {
        for (int k = 0; k < n; ++k)
            visit(row[k]);
    });
}

//! Number of neighbours of row i.
template <int Dim, class Space>
KOKKOS_INLINE_FUNCTION std::size_t listedCount(const NeighborList<Dim, Space>& list,
                                               const Index i) {
    if (list.storage == NeighborStorage::Indices)
        return list.offsets(i + 1) - list.offsets(i);
    std::size_t count = 0;
    for (std::size_t w = list.row_words(i); w < list.row_words(i + 1); ++w)
        count += setBits(list.words(w));
    return count;
}

namespace Impl {

//! The rows of `list` as compressed rows of indices: (offsets, neighbours).
template <int Dim, class Space>
std::pair<Kokkos::View<std::size_t*, typename Space::memory_space>,
          Kokkos::View<Index*, typename Space::memory_space>>
expandRows(const NeighborList<Dim, Space>& list) {
    using Mem = typename Space::memory_space;
    Kokkos::View<std::size_t*, Mem> offsets("billow::NeighborList::offsets", list.n_query + 1);
    Kokkos::parallel_for(
        "billow::NeighborList::expandCount", Kokkos::RangePolicy<Space>(0, list.n_query),
        KOKKOS_LAMBDA(const Index i) { offsets(i + 1) = listedCount(list, i); });
    const std::size_t pairs = countsToOffsets<Space>("billow::NeighborList::expandScan", offsets);
    Kokkos::View<Index*, Mem> neighbors(
        Kokkos::view_alloc("billow::NeighborList::neighbors", Kokkos::WithoutInitializing), pairs);
    Kokkos::parallel_for(
        "billow::NeighborList::expandFill", Kokkos::RangePolicy<Space>(0, list.n_query),
        KOKKOS_LAMBDA(const Index i) {
            std::size_t k = offsets(i);
            forEachListed(list, i, [&](const Index j) { neighbors(k++) = j; });
        });
    Space().fence();
    return {offsets, neighbors};
}

} // namespace Impl

namespace Impl {

//! Calls visit(k, inside) for every candidate k (a place in cell order) in the stencil of
//! cell `cell`, in list order; `inside` says whether it meets the criterion for i (at xi, radius
//! R_i) given the cell-ordered copies `xs` (positions) and `rs` (radii). i itself is among
//! the candidates (inside whenever R_i > 0). Candidates stream through memory, and the caller
//! can count without a branch. With `Wraps` (a stencil around a wrapping edge: the rest need
//! not pay the rounding) the separations are the nearest images'.
template <bool Wraps, int Dim, class XView, class RView, class IView, class Visit>
KOKKOS_FORCEINLINE_FUNCTION void
forEachCandidate(const double* xi, const double R_i, const int cell, const XView& xs,
                 const RView& rs, const NeighborCriterion criterion, const CellGrid<Dim>& grid,
                 const IView& cell_offsets, const Visit& visit) {
    const bool symmetric = criterion == NeighborCriterion::Symmetric;
    StencilRows<Dim> rows(grid, cell);
    do {
        const int first = rows.firstCell(grid);
        const Index end = cell_offsets(first + rows.rowCells());
        for (Index k = cell_offsets(first); k < end; ++k) {
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                const double dx = Wraps ? grid.separation(xi[d] - xs(k, d), d) : xi[d] - xs(k, d);
                r2 += dx * dx;
            }
            const double R = symmetric && rs(k) > R_i ? rs(k) : R_i;
            visit(k, r2 < R * R);
        }
    } while (rows.next());
}

//! Candidates in the stencil of the cell at coordinates `c` (i itself included).
template <int Dim, class IView>
KOKKOS_INLINE_FUNCTION std::size_t candidateCount(const int* c, const CellGrid<Dim>& grid,
                                                  const IView& cell_offsets) {
    StencilRows<Dim> rows(grid, c);
    std::size_t count = 0;
    do {
        const int first = rows.firstCell(grid);
        count += cell_offsets(first + rows.rowCells()) - cell_offsets(first);
    } while (rows.next());
    return count;
}

} // namespace Impl

//! Builds the neighbour list of particles [0, n_query) against [0, n_total) of `x`.
//! `radius` holds the search radius of all n_total particles; the grid must be made for the
//! largest of them (CellGrid::make's `radius`), and along a dimension where it wraps the
//! positions must lie in the period (wrapped into the box). With particle IDs `ids`, each row is
//! ordered by stencil cell then ID: the same on every rank count, given the same grid, so the
//! gather sums are the same bits however the particles are distributed.
template <int Dim, class Space = ExecSpace>
NeighborList<Dim, Space>
buildNeighborList(const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                  const Kokkos::View<double*, typename Space::memory_space>& radius, Index n_query,
                  Index n_total, const CellGrid<Dim>& grid, NeighborCriterion criterion,
                  const Kokkos::View<const ParticleId*, typename Space::memory_space>& ids = {},
                  NeighborStorage storage = NeighborStorage::Indices) {
    using Mem = typename Space::memory_space;
    NeighborList<Dim, Space> list;
    list.storage = NeighborStorage::Bits;
    list.grid = grid;
    list.n_query = n_query;
    {
        const auto cells = cellSort<Dim, Space>(x, n_total, grid, ids);
        list.cell_offsets = cells.cell_offsets;
        list.sorted = cells.sorted;
    }
    const auto cell_offsets = list.cell_offsets;
    const auto sorted = list.sorted;
    Kokkos::View<double* [Dim], Mem> xs(
        Kokkos::view_alloc("billow::NeighborList::xs", Kokkos::WithoutInitializing), n_total);
    Kokkos::View<double*, Mem> rs(
        Kokkos::view_alloc("billow::NeighborList::rs", Kokkos::WithoutInitializing), n_total);
    Kokkos::parallel_for(
        "billow::NeighborList::gather", Kokkos::RangePolicy<Space>(0, n_total),
        KOKKOS_LAMBDA(const Index k) {
            const Index j = sorted(k);
            for (int d = 0; d < Dim; ++d)
                xs(k, d) = x(j, d);
            rs(k) = radius(j);
        });

    list.row_cell = Kokkos::View<int*, Mem>(
        Kokkos::view_alloc("billow::NeighborList::rowCell", Kokkos::WithoutInitializing), n_query);
    list.row_words = Kokkos::View<std::size_t*, Mem>("billow::NeighborList::rowWords", n_query + 1);
    const auto row_cell = list.row_cell;
    const auto row_words = list.row_words;
    Kokkos::parallel_for(
        "billow::NeighborList::count", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i) {
            int c[Dim];
            for (int d = 0; d < Dim; ++d)
                c[d] = grid.coord(x(i, d), d);
            row_cell(i) = grid.linear(c);
            row_words(i + 1) = (Impl::candidateCount<Dim>(c, grid, cell_offsets) + 63) / 64;
        });
    const std::size_t n_words = countsToOffsets<Space>("billow::NeighborList::scan", row_words);
    list.words = Kokkos::View<std::uint64_t*, Mem>(
        Kokkos::view_alloc("billow::NeighborList::words", Kokkos::WithoutInitializing), n_words);
    const auto words = list.words;
    Kokkos::parallel_reduce(
        "billow::NeighborList::fill", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i, std::size_t& pairs) {
            double xi[Dim];
            for (int d = 0; d < Dim; ++d)
                xi[d] = x(i, d);
            std::size_t w = row_words(i);
            std::uint64_t word = 0;
            int bit = 0;
            const auto pack = [&](const Index k, const bool inside) {
                const bool listed = inside && sorted(k) != i;
                word |= std::uint64_t(listed) << bit;
                pairs += listed;
                if (++bit == 64) {
                    words(w++) = word;
                    word = 0;
                    bit = 0;
                }
            };
            int c[Dim];
            for (int d = 0; d < Dim; ++d)
                c[d] = grid.coord(xi[d], d);
            // Nearest images only where the stencil wraps: the rounding doubled this pass.
            if (grid.stencilWraps(c))
                Impl::forEachCandidate<true, Dim>(xi, radius(i), row_cell(i), xs, rs, criterion,
                                                  grid, cell_offsets, pack);
            else
                Impl::forEachCandidate<false, Dim>(xi, radius(i), row_cell(i), xs, rs, criterion,
                                                   grid, cell_offsets, pack);
            if (bit > 0)
                words(w) = word;
        },
        list.n_pairs);
    Space().fence();
    xs = {}; // the copies are done with: freed before the expansion allocates its rows
    rs = {};
    if (storage == NeighborStorage::Indices) {
        NeighborList<Dim, Space> indexed;
        indexed.n_query = n_query;
        indexed.grid = grid; // the pair loops' nearest images
        std::tie(indexed.offsets, indexed.neighbors) = Impl::expandRows(list);
        // Counted from the decoded rows, not copied from the fill's count: the two must agree.
        indexed.n_pairs = indexed.neighbors.extent(0);
        return indexed;
    }
    return list;
}

//! A list's rows as indices on the host (offsets of size n_query+1, then the neighbours row
//! by row), for tests and diagnostics.
struct ListedRows {
    std::vector<std::size_t> offsets; //!< row i: neighbors[offsets[i], offsets[i+1])
    std::vector<Index> neighbors;     //!< neighbour indices, row by row, in list order
};

//! Decodes every row of `list` (on its own back end) into ListedRows.
template <int Dim, class Space>
ListedRows listedRows(const NeighborList<Dim, Space>& list) {
    const auto rows = Impl::expandRows(list);
    const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.first);
    const auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.second);
    ListedRows listed;
    listed.offsets.assign(offsets.data(), offsets.data() + offsets.extent(0));
    listed.neighbors.assign(neighbors.data(), neighbors.data() + neighbors.extent(0));
    return listed;
}

} // namespace billow
