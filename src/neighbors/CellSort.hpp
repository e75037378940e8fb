//! \brief Device-side counting sort of particles by cell: offsets per cell and cell-ordered
//! indices.
//!
//! Counting with atomics gives exact counts; the fill order inside a cell is then made
//! deterministic by sorting each cell's (short) segment by particle index, so the result is the
//! same on every back end and thread count.
#pragma once

#include "core/Scan.hpp"
#include "core/Types.hpp"
#include "neighbors/CellGrid.hpp"

namespace billow {

//! Particles [0, n) grouped by cell, in memory space `Mem`.
template <class Mem = MemSpace>
struct CellSortResult {
    Kokkos::View<Index*, Mem>
        cell_offsets; //!< size cells+1; cell c holds sorted[offsets(c), offsets(c+1))
    Kokkos::View<Index*, Mem> sorted;  //!< particle indices in cell order (see cellSort)
    Kokkos::View<Index*, Mem> cell_of; //!< cell of each particle
};

//! Sorts the first `n` positions of `x` into the cells of `grid`. Inside a cell particles are
//! ordered by `key` (then index) when a key is given, else by index: keyed by particle ID, the
//! order depends only on where particles are, not on how they are numbered on this rank.
template <int Dim, class Space = ExecSpace>
CellSortResult<typename Space::memory_space>
cellSort(const Kokkos::View<double* [Dim], typename Space::memory_space>& x, Index n,
         const CellGrid<Dim>& grid,
         const Kokkos::View<const ParticleId*, typename Space::memory_space>& key = {}) {
    using Mem = typename Space::memory_space;
    const int n_cells = grid.count();
    CellSortResult<Mem> r;
    r.cell_of = Kokkos::View<Index*, Mem>("billow::CellSort::cell_of", n);
    r.cell_offsets = Kokkos::View<Index*, Mem>("billow::CellSort::offsets", n_cells + 1);
    r.sorted = Kokkos::View<Index*, Mem>("billow::CellSort::sorted", n);
    auto cell_of = r.cell_of;
    auto offsets = r.cell_offsets;
    auto sorted = r.sorted;
    Kokkos::View<Index*, Mem> fill("billow::CellSort::fill", n_cells);

    Kokkos::parallel_for(
        "billow::CellSort::count", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(const Index i) {
            int c[Dim];
            for (int d = 0; d < Dim; ++d)
                c[d] = grid.coord(x(i, d), d);
            const int cell = grid.linear(c);
            cell_of(i) = cell;
            Kokkos::atomic_increment(&offsets(cell + 1));
        });
    countsToOffsets<Space>("billow::CellSort::scan", offsets);
    Kokkos::parallel_for(
        "billow::CellSort::fill", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(const Index i) {
            const int cell = cell_of(i);
            sorted(offsets(cell) + Kokkos::atomic_fetch_add(&fill(cell), 1)) = i;
        });
    Kokkos::parallel_for(
        "billow::CellSort::order", Kokkos::RangePolicy<Space>(0, n_cells),
        KOKKOS_LAMBDA(const int c) {
            // Insertion sort: cells hold tens to a few hundred particles.
            const bool keyed = key.extent(0) > 0;
            for (Index k = offsets(c) + 1; k < offsets(c + 1); ++k) {
                const Index moving = sorted(k);
                const ParticleId moving_key = keyed ? key(moving) : 0;
                Index m = k - 1;
                while (m >= offsets(c) &&
                       (keyed ? key(sorted(m)) > moving_key ||
                                    (key(sorted(m)) == moving_key && sorted(m) > moving)
                              : sorted(m) > moving)) {
                    sorted(m + 1) = sorted(m);
                    --m;
                }
                sorted(m + 1) = moving;
            }
        });
    Space().fence();
    return r;
}

// The cell sort on the default execution space, compiled once per dimension
// (src/neighbors/NeighborList.cpp).
#define BILLOW_CELL_SORT_EXTERN(Dim)                                                               \
    extern template CellSortResult<MemSpace> cellSort<Dim, ExecSpace>(                             \
        const Kokkos::View<double* [Dim], MemSpace>&, Index, const CellGrid<Dim>&,                 \
        const Kokkos::View<const ParticleId*, MemSpace>&);
BILLOW_CELL_SORT_EXTERN(1)
BILLOW_CELL_SORT_EXTERN(2)
BILLOW_CELL_SORT_EXTERN(3)
#undef BILLOW_CELL_SORT_EXTERN

} // namespace billow
