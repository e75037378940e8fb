//! \brief The neighbour list over its life: built for search radii 2h (1 + skin), kept while it
//! still holds every pair the current h can need (Verlet reuse), and the build's positions and
//! h, which the validity test, the h iteration's limits and a checkpoint read.
//!
//! Only this room knows a list's forms: a Cells list keeps the build's positions itself (in cell
//! order), the other forms keep them here.
#pragma once

#include "core/Types.hpp"
#include "neighbors/NeighborList.hpp"

#include <cstddef>

namespace billow {

//! A neighbour list and what its reuse needs.
template <int Dim>
class VerletList {
public:
    //! A list for search radii 2h (1 + `skin`) holding the pairs of `criterion`, kept in the
    //! form `storage` (the same pairs in the same order whatever the form).
    VerletList(double skin, NeighborCriterion criterion, NeighborStorage storage)
        : _skin(skin), _criterion(criterion), _storage(storage) {}

    //! Search radius per unit h: the support 2h widened by the skin.
    double searchFactor() const { return 2.0 * (1.0 + _skin); }
    //! The list.
    const NeighborList<Dim>& list() const { return _list; }
    //! Whether the list is of the current locals (none migrated or reordered since the build).
    bool current() const { return _current; }

    //! Builds the rows of the first `n_local` particles of `x` against all `n_total` (locals
    //! then ghosts) for radii searchFactor() h, on `grid`; `ids` order each cell's particles.
    void build(const VectorView<Dim>& x, const ScalarView<>& h, Index n_local, Index n_total,
               const CellGrid<Dim>& grid, const Kokkos::View<const ParticleId*, MemSpace>& ids);
    //! The locals are no longer the list's (migration moved them): its rows stay, for the pair
    //! work they give the domains, until the next build.
    void forgetParticles();

    //! The largest squared distance a local of `x` (the first `n`) moved since the build;
    //! 1e300 when the list is not of the current locals.
    double largestMove2(const VectorView<Dim>& x, Index n) const;
    //! How many of the first `n` locals need a wider search than they were listed with:
    //! 2 h + margin above the build's radius.
    Index outgrown(const ScalarView<>& h, Index n, double margin) const;
    //! Records the largest move since the build, as the validity test measured it.
    void setDisplacement(double displacement) { _displacement = displacement; }
    //! The largest move since the build.
    double displacement() const { return _displacement; }

    //! h of the locals at the build: their search radii are searchFactor() times these.
    const ScalarView<>& buildSmoothingLengths() const { return _h_built; }
    //! Positions of the locals at the build.
    VectorView<Dim> buildPositions() const;

    //! Each local's pair work: 1 + its row's pairs (a Cells row: the candidates it tests), or 1
    //! without rows for the first `n`. The domains' weights.
    ScalarView<> pairWork(Index n) const;
    //! Sets needed(j - n_local) for every ghost j that a row of `rows` holds. Rows may share a
    //! ghost: the stores are atomic, and the flags are the same whatever the order.
    void flagGhosts(const IndexView<>& rows, Index n_local,
                    const Kokkos::View<int*, MemSpace>& needed) const;

    //! Bytes the list and its build state keep allocated.
    std::size_t bytes() const;

private:
    double _skin;
    NeighborCriterion _criterion;
    NeighborStorage _storage;
    NeighborList<Dim> _list;
    bool _current = false;    // the list is of the current locals
    VectorView<Dim> _x_built; // the build's positions, but for a Cells list (it keeps them)
    ScalarView<> _h_built;    // h at the build: the radii were searchFactor() h
    double _displacement = 0.0;
};

} // namespace billow
