//! \brief Full (gather-form) neighbour lists in compressed rows, built from a cell sort.
//!
//! Every local particle i gets all j != i (locals and ghosts) that satisfy the criterion; the
//! list is ordered by stencil cell then particle index, so it is identical on every back end.
#pragma once

#include "core/Scan.hpp"
#include "core/Types.hpp"
#include "neighbors/CellSort.hpp"

namespace billow {

//! Which pairs a list holds, given a search radius R per particle.
enum class NeighborCriterion {
    Gather,   //!< r_ij < R_i (density-like passes: i's own support)
    Symmetric //!< r_ij < max(R_i, R_j) (force-like passes: either support)
};

//! Neighbours of particles [0, n_query) in compressed-row form.
template <class Space = ExecSpace>
struct NeighborList {
    using Mem = typename Space::memory_space;
    Kokkos::View<std::size_t*, Mem> offsets; //!< size n_query+1
    Kokkos::View<Index*, Mem> neighbors;     //!< neighbour indices, row by row
    Index n_query = 0;                       //!< number of rows

    //! Number of stored pairs.
    std::size_t pairs() const {
        std::size_t total = 0;
        Kokkos::deep_copy(total, Kokkos::subview(offsets, n_query));
        return total;
    }
};

namespace Impl {

//! Calls visit(k, inside) for every candidate k (a position in cell order) in the stencil of i's
//! cell (reach cells each way, clipped at the grid edges so no cell is visited twice); `inside`
//! says whether it meets the criterion. i itself is among the candidates (inside whenever
//! R_i > 0). Cells are stored x-fastest, so each x-row of the stencil is one contiguous range of
//! the cell-ordered copies `xs` (positions) and `rs` (radii): candidates stream through memory,
//! and the caller can count without a branch.
template <int Dim, class XView, class RView, class IView, class Visit>
KOKKOS_INLINE_FUNCTION void
forEachNeighbor(const Index i, const XView& x, const RView& radius, const XView& xs,
                const RView& rs, const NeighborCriterion criterion, const CellGrid<Dim>& grid,
                const IView& offsets, const Visit& visit) {
    int lo[Dim], hi[Dim];
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) {
        xi[d] = x(i, d);
        const int c = grid.coord(xi[d], d);
        lo[d] = c - grid.reach[d] > 0 ? c - grid.reach[d] : 0;
        hi[d] = c + grid.reach[d] < grid.n[d] ? c + grid.reach[d] : grid.n[d] - 1;
    }
    const double R_i = radius(i);
    const bool symmetric = criterion == NeighborCriterion::Symmetric;
    int s[Dim];
    for (int d = 0; d < Dim; ++d)
        s[d] = lo[d];
    while (true) {
        const int first = grid.linear(s);
        const Index end = offsets(first + hi[0] - lo[0] + 1);
        for (Index k = offsets(first); k < end; ++k) {
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                const double dx = xi[d] - xs(k, d);
                r2 += dx * dx;
            }
            const double R = symmetric && rs(k) > R_i ? rs(k) : R_i;
            visit(k, r2 < R * R);
        }
        // Odometer over the rows of the stencil (dimensions 1..Dim-1), matching CellGrid::linear.
        int d = 1;
        while (d < Dim && ++s[d] > hi[d]) {
            s[d] = lo[d];
            ++d;
        }
        if (d >= Dim)
            break;
    }
}

} // namespace Impl

//! Builds the neighbour list of particles [0, n_query) against [0, n_total) of `x`.
//! `radius` holds the search radius of all n_total particles; the grid must be made for the
//! largest of them (CellGrid::make's `radius`). With particle IDs `ids`, each row is ordered by
//! stencil cell then ID: the same on every rank count, given the same grid, so the gather
//! sums are the same bits however the particles are distributed.
template <int Dim, class Space = ExecSpace>
NeighborList<Space>
buildNeighborList(const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                  const Kokkos::View<double*, typename Space::memory_space>& radius, Index n_query,
                  Index n_total, const CellGrid<Dim>& grid, NeighborCriterion criterion,
                  const Kokkos::View<const ParticleId*, typename Space::memory_space>& ids = {}) {
    using Mem = typename Space::memory_space;
    const auto cells = cellSort<Dim, Space>(x, n_total, grid, ids);
    const auto cell_offsets = cells.cell_offsets;
    const auto sorted = cells.sorted;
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

    NeighborList<Space> list;
    list.n_query = n_query;
    list.offsets = Kokkos::View<std::size_t*, Mem>("billow::NeighborList::offsets", n_query + 1);
    auto offsets = list.offsets;
    Kokkos::parallel_for(
        "billow::NeighborList::count", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i) {
            std::size_t inside = 0;
            Impl::forEachNeighbor<Dim>(i, x, radius, xs, rs, criterion, grid, cell_offsets,
                                       [&](Index, bool in) { inside += in; });
            offsets(i + 1) = inside - (radius(i) > 0.0 ? 1 : 0); // i is not its own neighbour
        });
    const std::size_t pairs = countsToOffsets<Space>("billow::NeighborList::scan", offsets);
    list.neighbors = Kokkos::View<Index*, Mem>(
        Kokkos::view_alloc("billow::NeighborList::neighbors", Kokkos::WithoutInitializing), pairs);
    auto neighbors = list.neighbors;
    Kokkos::parallel_for(
        "billow::NeighborList::fill", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i) {
            std::size_t k = offsets(i);
            Impl::forEachNeighbor<Dim>(i, x, radius, xs, rs, criterion, grid, cell_offsets,
                                       [&](Index c, bool in) {
                                           if (in && sorted(c) != i)
                                               neighbors(k++) = sorted(c);
                                       });
        });
    Space().fence();
    return list;
}

} // namespace billow
