//! \brief Full (gather-form) neighbour lists built from a cell sort, stored as indices, as
//! one bit per stencil candidate, or not at all (the candidates tested at each traversal).
//!
//! Every local particle i gets all j != i (locals and ghosts) that satisfy the criterion, in
//! stencil cell order, then cell order (particle ID order within a cell): the same on every
//! back end and rank count. The build makes the bit form (but for Cells): it keeps the cell
//! order of all particles, and row i holds one bit per candidate of its stencil (the particles of
//! the cells within reach of i's cell), set where the candidate is a neighbour. At two cells per
//! radius the stencil holds ~3.7 candidates per listed pair, so a row takes about a ninth of
//! the memory of 32-bit indices; decoding it costs the pair loops time (docs/performance.md).
//! NeighborStorage::Indices expands the bits into compressed rows of indices once per build.
//! Both stored forms visit the same pairs in the same order: a run gives the same bits with either.
//! NeighborStorage::Cells keeps no rows: it keeps the build's positions and radii in cell order
//! instead, and each traversal tests the stencil's candidates again, as SWIFT's cell pairs do.
//! The test is the build's, on the build's values, so the rows are the bit form's for the
//! list's whole life (on a host back end: a device compiler may fuse the two tests'
//! multiply-adds differently); the candidates stream through memory in cell order.
#pragma once

#include "Macros.hpp"
#include "core/Scan.hpp"
#include "core/Types.hpp"
#include "neighbors/Bits.hpp"
#include "neighbors/CellSort.hpp"
#include "neighbors/ListForms.hpp"
#include "neighbors/StencilReach.hpp"

#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace billow {

//! Neighbours of particles [0, n_query), in one of the forms of NeighborStorage.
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
    // on; bit t is set when the t-th candidate of its stencil is a neighbour. Cells: the
    // candidates of row i's stencil that meet `criterion` at the build (Impl::CellCursor).
    Kokkos::View<Index*, Mem> cell_offsets;    //!< cell c: places [cell_offsets(c), (c+1))
    Kokkos::View<Index*, Mem> sorted;          //!< the particle at each place of the cell order
    Kokkos::View<int*, Mem> row_cell;          //!< cell of row i at the build
    Kokkos::View<std::size_t*, Mem> row_words; //!< size n_query+1
    Kokkos::View<std::uint64_t*, Mem> words;   //!< the rows' bits
    Kokkos::View<double* [Dim], Kokkos::LayoutLeft, Mem>
        xs;                              //!< Cells: the build's position at each place
    Kokkos::View<double*, Mem> rs;       //!< Cells: the build's radius at each place
    Kokkos::View<Index*, Mem> row_place; //!< Cells: the place of row i in the cell order
    double max_radius = 0.0;             //!< Cells: the largest radius
    NeighborCriterion criterion = NeighborCriterion::Gather; //!< Cells: the build's criterion

    //! Places past the last that xs and rs hold (zeros): a Cells test runs in whole vectors.
    static constexpr Index kPadding = 16;

    //! Number of stored pairs.
    std::size_t pairs() const { return n_pairs; }
    //! Bytes the list keeps allocated.
    std::size_t bytes() const {
        return offsets.span() * sizeof(std::size_t) + neighbors.span() * sizeof(Index) +
               cell_offsets.span() * sizeof(Index) + sorted.span() * sizeof(Index) +
               row_cell.span() * sizeof(int) + row_words.span() * sizeof(std::size_t) +
               words.span() * sizeof(std::uint64_t) + xs.span() * sizeof(double) +
               rs.span() * sizeof(double) + row_place.span() * sizeof(Index);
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

//! Decodes one row of a Cells list, a batch of indices at a time: the candidates of the row's
//! stencil, in list order, that met the build's criterion (NeighborList::fill's test, to the
//! bit, on the same values), among the cells within the largest radius of x_i (StencilReach:
//! the others hold none; skipping them takes a third of the candidates). The rows are the bit
//! form's. An empty cursor for the other forms.
template <int Dim, class Space>
struct CellCursor {
    const Index* cell_offsets; //!< the list's cell offsets
    const Index* sorted;       //!< its cell order
    const double* rs;          //!< the build's radii in cell order
    const double* xs;          //!< its positions in cell order, dimension by dimension
    std::size_t xs_stride;     //!< from one dimension to the next
    CellGrid<Dim> grid;        //!< the list's grid
    StencilRows<Dim> stencil;  //!< the current stencil row
    StencilReach<Dim> reach;   //!< which of its cells can hold a pair
    int c[Dim] = {};           //!< the row's cell
    Index i = 0;               //!< the row
    Index self = 0;            //!< its place in the cell order
    double xi[Dim] = {};       //!< its position at the build
    double R_i = 0.0;          //!< its radius
    bool symmetric = false;    //!< NeighborCriterion::Symmetric
    bool wraps = false;        //!< separations of nearest images (as the build's)
    bool done = true;          //!< past the stencil's last row
    Index k = 0, end = 0;      //!< the next candidate's place; the end of its stencil row

    KOKKOS_INLINE_FUNCTION CellCursor(const NeighborList<Dim, Space>& list, const Index i_)
        : cell_offsets(list.cell_offsets.data()), sorted(list.sorted.data()), rs(list.rs.data()),
          xs(list.xs.data()), xs_stride(list.xs.stride_1()), grid(list.grid), i(i_) {
        if (list.storage != NeighborStorage::Cells)
            return;
        int cell = list.row_cell(i);
        self = list.row_place(i);
        for (int d = 0; d < Dim; ++d) {
            c[d] = cell % grid.n[d];
            cell /= grid.n[d];
            xi[d] = xs[self + d * xs_stride];
        }
        stencil = StencilRows<Dim>(grid, c);
        wraps = grid.stencilWraps(c);
        R_i = rs[self];
        symmetric = list.criterion == NeighborCriterion::Symmetric;
        const double R_pair = symmetric && list.max_radius > R_i ? list.max_radius : R_i;
        reach.aim(grid, c, xi, R_pair);
        done = false;
        enterStencilRow();
    }

    //! Makes the candidates' range that of the current stencil row (piece), or of the next one
    //! with cells in reach; done past the last.
    KOKKOS_INLINE_FUNCTION void enterStencilRow() {
        do {
            // The piece's cells as unwrapped x coordinates [u0, u1], clipped to the reach.
            const int u0 = stencil.lo[0] + (stencil.piece == 0 ? 0 : stencil.count_x[0]);
            const int u1 = u0 + stencil.rowCells() - 1;
            int lo = u0, hi = u1;
            if (reach.active) {
                const double gap2 = reach.rowGap2(stencil, c);
                if (!(gap2 < reach.R2))
                    continue;
                int first, last;
                reach.xCells(grid, c[0], gap2, first, last);
                lo = first > u0 ? first : u0;
                hi = last < u1 ? last : u1;
                if (lo > hi)
                    continue;
            }
            const int first_cell = stencil.firstCell(grid);
            k = cell_offsets[first_cell + (lo - u0)];
            end = cell_offsets[first_cell + (hi - u0) + 1];
            return;
        } while (stencil.next());
        done = true;
    }

    //! Tests candidates of the current stencil row into batch[out, capacity); returns the new
    //! out. A chunk at a time: its tests first, in a loop without branches that the compiler
    //! vectorises (a candidate tested alone costs about a pair's work), then its neighbours in
    //! order, each written and counted without a branch. The tests run in whole vectors, past
    //! the chunk's end into the next cells or the padding, and count only the chunk's: a
    //! stencil row holds ~20 candidates, too few to leave to remainder loops.
    template <bool Wraps>
    KOKKOS_INLINE_FUNCTION int scan(Index* batch, int out, const int capacity) {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
        constexpr Index kChunk = 8; // a device thread's arrays live in slow local memory
        constexpr Index kWhole = 1;
#else
        constexpr Index kChunk = 64;
        constexpr Index kWhole = 8; // the doubles of a 64-byte vector
#endif
        static_assert(kChunk % kWhole == 0 && kWhole <= NeighborList<Dim, Space>::kPadding,
                      "whole vectors of a chunk stay within the padding");
        while (k < end && out < capacity) {
            Index m = end - k < kChunk ? end - k : kChunk;
            m = capacity - out < m ? capacity - out : m;
            const Index tested = (m + kWhole - 1) / kWhole * kWhole;
            const Index* place = sorted + k;
            int inside[kChunk];
            for (Index t = 0; t < tested; ++t) {
                double r2 = 0.0;
                for (int d = 0; d < Dim; ++d) {
                    const double x_k = xs[k + t + d * xs_stride];
                    const double dx = Wraps ? grid.separation(xi[d] - x_k, d) : xi[d] - x_k;
                    r2 += dx * dx;
                }
                const double R_j = rs[k + t];
                const double R = symmetric & (R_j > R_i) ? R_j : R_i;
                inside[t] = (r2 < R * R) & (k + t != self) & (t < m);
            }
            for (Index t = 0; t < m; ++t) {
                batch[out] = place[t];
                out += inside[t];
            }
            k += m;
        }
        return out;
    }

    //! Decodes into `batch` until it is full or the row is done; returns how many it wrote (0
    //! once the row is done). Kept out of line, as ListCursor::fill.
    template <int Capacity>
    BILLOW_NOINLINE_FUNCTION int fill(Index* batch) {
        int out = 0;
        while (!done && out < Capacity) {
            out = wraps ? scan<true>(batch, out, Capacity) : scan<false>(batch, out, Capacity);
            if (k == end) {
                if (stencil.next())
                    enterStencilRow();
                else
                    done = true;
            }
        }
        return out;
    }
};

} // namespace Impl

//! Calls visit_span(row, n) for consecutive runs row[0, n) of the neighbours of row i, in list
//! order: an index row is one run, a bit-form or Cells row is decoded into a batch of indices
//! at a time.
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
    constexpr int kBatch = 512;     // a row of up to ~450 neighbours in one batch
#endif
    const NeighborStorage storage = list.storage;
    Impl::ListCursor<Dim, Space> bits(list, i);
    Impl::CellCursor<Dim, Space> cells(list, i);
    Index batch[kBatch];
    const Index* row = batch;
    int n;
    if (storage == NeighborStorage::Indices) {
        row = list.neighbors.data() + list.offsets(i);
        n = static_cast<int>(list.offsets(i + 1) - list.offsets(i));
    } else {
        n = storage == NeighborStorage::Bits ? bits.template fill<kBatch>(batch)
                                             : cells.template fill<kBatch>(batch);
    }
    // One call of visit_span: it is the pass' pair loop, inlined once.
    while (n > 0) {
        visit_span(row, n);
        row = batch;
        n = storage == NeighborStorage::Indices ? 0
            : storage == NeighborStorage::Bits  ? bits.template fill<kBatch>(batch)
                                                : cells.template fill<kBatch>(batch);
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

namespace Impl {
//! Number of entries of row i of a list that stores its rows (indices or bits).
template <int Dim, class Space>
KOKKOS_INLINE_FUNCTION std::size_t storedCount(const NeighborList<Dim, Space>& list,
                                               const Index i) {
    if (list.storage == NeighborStorage::Indices)
        return list.offsets(i + 1) - list.offsets(i);
    std::size_t count = 0;
    for (std::size_t w = list.row_words(i); w < list.row_words(i + 1); ++w)
        count += setBits(list.words(w));
    return count;
}
} // namespace Impl

//! Number of neighbours of row i.
template <int Dim, class Space>
KOKKOS_INLINE_FUNCTION std::size_t listedCount(const NeighborList<Dim, Space>& list,
                                               const Index i) {
    if (list.storage != NeighborStorage::Cells)
        return Impl::storedCount(list, i);
    std::size_t count = 0;
    Impl::CellCursor<Dim, Space> cursor(list, i);
    Index batch[64];
    for (int n = cursor.template fill<64>(batch); n > 0; n = cursor.template fill<64>(batch))
        count += n;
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

//! Candidates in the stencil of a cell, given by its coordinates or its linear index (i itself
//! included).
template <int Dim, class Cell, class IView>
KOKKOS_INLINE_FUNCTION std::size_t candidateCount(const Cell& cell, const CellGrid<Dim>& grid,
                                                  const IView& cell_offsets) {
    StencilRows<Dim> rows(grid, cell);
    std::size_t count = 0;
    do {
        const int first = rows.firstCell(grid);
        count += cell_offsets(first + rows.rowCells()) - cell_offsets(first);
    } while (rows.next());
    return count;
}

} // namespace Impl

//! The pair loops' work in row i, without positions: its neighbours, or the candidates a Cells
//! row tests (its stencil's, less i).
template <int Dim, class Space>
KOKKOS_INLINE_FUNCTION std::size_t rowWork(const NeighborList<Dim, Space>& list, const Index i) {
    if (list.storage != NeighborStorage::Cells)
        return Impl::storedCount(list, i);
    return Impl::candidateCount<Dim>(list.row_cell(i), list.grid, list.cell_offsets) - 1;
}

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
    const bool keep_bits = storage != NeighborStorage::Cells;

    list.row_cell = Kokkos::View<int*, Mem>(
        Kokkos::view_alloc("billow::NeighborList::rowCell", Kokkos::WithoutInitializing), n_query);
    if (keep_bits)
        list.row_words =
            Kokkos::View<std::size_t*, Mem>("billow::NeighborList::rowWords", n_query + 1);
    const auto row_cell = list.row_cell;
    const auto row_words = list.row_words;
    Kokkos::parallel_for(
        "billow::NeighborList::count", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i) {
            int c[Dim];
            for (int d = 0; d < Dim; ++d)
                c[d] = grid.coord(x(i, d), d);
            row_cell(i) = grid.linear(c);
            if (keep_bits)
                row_words(i + 1) = (Impl::candidateCount<Dim>(c, grid, cell_offsets) + 63) / 64;
        });
    // The candidates' positions and radii in cell order: the fill pass streams through them,
    // and a Cells list keeps them for its traversals.
    const Index padded = n_total + NeighborList<Dim, Space>::kPadding;
    Kokkos::View<double* [Dim], Kokkos::LayoutLeft, Mem> xs("billow::NeighborList::xs", padded);
    Kokkos::View<double*, Mem> rs("billow::NeighborList::rs", padded);
    Kokkos::parallel_for(
        "billow::NeighborList::gather", Kokkos::RangePolicy<Space>(0, n_total),
        KOKKOS_LAMBDA(const Index k) {
            const Index j = sorted(k);
            for (int d = 0; d < Dim; ++d)
                xs(k, d) = x(j, d);
            rs(k) = radius(j);
        });
    if (!keep_bits) {
        list.storage = NeighborStorage::Cells;
        list.xs = xs;
        list.rs = rs;
        list.criterion = criterion;
        list.row_place = Kokkos::View<Index*, Mem>(
            Kokkos::view_alloc("billow::NeighborList::rowPlace", Kokkos::WithoutInitializing),
            n_query);
        const auto row_place = list.row_place;
        Kokkos::parallel_for(
            "billow::NeighborList::rowPlace", Kokkos::RangePolicy<Space>(0, n_total),
            KOKKOS_LAMBDA(const Index k) {
                if (sorted(k) < n_query)
                    row_place(sorted(k)) = k;
            });
        Kokkos::parallel_reduce(
            "billow::NeighborList::maxRadius", Kokkos::RangePolicy<Space>(0, n_total),
            KOKKOS_LAMBDA(const Index k, double& m) { m = rs(k) > m ? rs(k) : m; },
            Kokkos::Max<double>(list.max_radius));
        Kokkos::parallel_reduce(
            "billow::NeighborList::countCells", Kokkos::RangePolicy<Space>(0, n_query),
            KOKKOS_LAMBDA(const Index i, std::size_t& pairs) { pairs += listedCount(list, i); },
            list.n_pairs);
        Space().fence();
        return list;
    }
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

// The list build and its decoding on the default execution space, compiled once per dimension
// (src/neighbors/NeighborList.cpp) rather than in every unit that builds a list.
#define BILLOW_NEIGHBOR_LIST_EXTERN(Dim)                                                           \
    extern template NeighborList<Dim, ExecSpace> buildNeighborList<Dim, ExecSpace>(                \
        const Kokkos::View<double* [Dim], MemSpace>&, const Kokkos::View<double*, MemSpace>&,      \
        Index, Index, const CellGrid<Dim>&, NeighborCriterion,                                     \
        const Kokkos::View<const ParticleId*, MemSpace>&, NeighborStorage);                        \
    extern template ListedRows listedRows(const NeighborList<Dim, ExecSpace>&);
BILLOW_NEIGHBOR_LIST_EXTERN(1)
BILLOW_NEIGHBOR_LIST_EXTERN(2)
BILLOW_NEIGHBOR_LIST_EXTERN(3)
#undef BILLOW_NEIGHBOR_LIST_EXTERN

} // namespace billow
