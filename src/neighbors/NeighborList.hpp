//! \brief Full (gather-form) neighbour lists in compressed rows, built from a cell sort.
//!
//! Every local particle i gets all j != i (locals and ghosts) that satisfy the criterion; the
//! list is ordered by stencil cell then particle index, so it is identical on every back end.
#pragma once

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

//! Visits every candidate j in the 3^Dim stencil of i's cell (clipped at the grid edges, so
//! no cell is visited twice) that meets the criterion.
template <int Dim, class XView, class RView, class Visit>
KOKKOS_INLINE_FUNCTION void forEachNeighbor(
    const Index i, const XView& x, const RView& radius, const NeighborCriterion criterion,
    const CellGrid<Dim>& grid, const Kokkos::View<Index*, typename XView::memory_space>& offsets,
    const Kokkos::View<Index*, typename XView::memory_space>& sorted, const Visit& visit) {
    int c[Dim], lo[Dim], hi[Dim];
    for (int d = 0; d < Dim; ++d) {
        c[d] = grid.coord(x(i, d), d);
        lo[d] = c[d] > 0 ? c[d] - 1 : 0;
        hi[d] = c[d] + 1 < grid.n[d] ? c[d] + 1 : grid.n[d] - 1;
    }
    const double R_i = radius(i);
    int s[Dim];
    for (int d = 0; d < Dim; ++d)
        s[d] = lo[d];
    while (true) {
        const int cell = grid.linear(s);
        for (Index k = offsets(cell); k < offsets(cell + 1); ++k) {
            const Index j = sorted(k);
            if (j == i)
                continue;
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                const double dx = x(i, d) - x(j, d);
                r2 += dx * dx;
            }
            double R = R_i;
            if (criterion == NeighborCriterion::Symmetric && radius(j) > R)
                R = radius(j);
            if (r2 < R * R)
                visit(j);
        }
        // Odometer over the stencil, x fastest, matching CellGrid::linear.
        int d = 0;
        while (d < Dim && ++s[d] > hi[d]) {
            s[d] = lo[d];
            ++d;
        }
        if (d == Dim)
            break;
    }
}

} // namespace Impl

//! Builds the neighbour list of particles [0, n_query) against [0, n_total) of `x`.
//! `radius` holds the search radius of all n_total particles; the grid's cells must be at least
//! as large as the largest radius (CellGrid::make with that minimum).
template <int Dim, class Space = ExecSpace>
NeighborList<Space>
buildNeighborList(const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                  const Kokkos::View<double*, typename Space::memory_space>& radius, Index n_query,
                  Index n_total, const CellGrid<Dim>& grid, NeighborCriterion criterion) {
    using Mem = typename Space::memory_space;
    const auto cells = cellSort<Dim, Space>(x, n_total, grid);
    const auto cell_offsets = cells.cell_offsets;
    const auto sorted = cells.sorted;

    NeighborList<Space> list;
    list.n_query = n_query;
    list.offsets = Kokkos::View<std::size_t*, Mem>("billow::NeighborList::offsets", n_query + 1);
    auto offsets = list.offsets;
    Kokkos::parallel_for(
        "billow::NeighborList::count", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i) {
            std::size_t count = 0;
            Impl::forEachNeighbor<Dim>(i, x, radius, criterion, grid, cell_offsets, sorted,
                                       [&](Index) { ++count; });
            offsets(i + 1) = count;
        });
    Kokkos::parallel_scan(
        "billow::NeighborList::scan", Kokkos::RangePolicy<Space>(0, n_query + 1),
        KOKKOS_LAMBDA(const Index i, std::size_t& partial, const bool final) {
            partial += offsets(i);
            if (final)
                offsets(i) = partial;
        });
    list.neighbors = Kokkos::View<Index*, Mem>(
        Kokkos::view_alloc("billow::NeighborList::neighbors", Kokkos::WithoutInitializing),
        list.pairs());
    auto neighbors = list.neighbors;
    Kokkos::parallel_for(
        "billow::NeighborList::fill", Kokkos::RangePolicy<Space>(0, n_query),
        KOKKOS_LAMBDA(const Index i) {
            std::size_t k = offsets(i);
            Impl::forEachNeighbor<Dim>(i, x, radius, criterion, grid, cell_offsets, sorted,
                                       [&](Index j) { neighbors(k++) = j; });
        });
    Space().fence();
    return list;
}

} // namespace billow
