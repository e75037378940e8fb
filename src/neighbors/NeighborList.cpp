//! \brief The cell sort, the list build and its decoding on the default execution space, once
//! per dimension.
#include "neighbors/NeighborList.hpp"

namespace billow {

#define BILLOW_NEIGHBOR_LIST(Dim)                                                                  \
    template NeighborList<Dim, ExecSpace> buildNeighborList<Dim, ExecSpace>(                       \
        const Kokkos::View<double* [Dim], MemSpace>&, const Kokkos::View<double*, MemSpace>&,      \
        Index, Index, const CellGrid<Dim>&, NeighborCriterion,                                     \
        const Kokkos::View<const ParticleId*, MemSpace>&, NeighborStorage);                        \
    template ListedRows listedRows(const NeighborList<Dim, ExecSpace>&);
BILLOW_NEIGHBOR_LIST(1)
BILLOW_NEIGHBOR_LIST(2)
BILLOW_NEIGHBOR_LIST(3)
#undef BILLOW_NEIGHBOR_LIST

#define BILLOW_CELL_SORT(Dim)                                                                      \
    template CellSortResult<MemSpace> cellSort<Dim, ExecSpace>(                                    \
        const Kokkos::View<double* [Dim], MemSpace>&, Index, const CellGrid<Dim>&,                 \
        const Kokkos::View<const ParticleId*, MemSpace>&);
BILLOW_CELL_SORT(1)
BILLOW_CELL_SORT(2)
BILLOW_CELL_SORT(3)
#undef BILLOW_CELL_SORT

} // namespace billow
