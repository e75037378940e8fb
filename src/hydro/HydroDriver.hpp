//! \brief Owns the particles of a run with their neighbour list, ghosts and domains, and launches
//! the schemes' passes over them.
//!
//! Schemes call pass() with a pair functor and the fields it reads from neighbours, and
//! forEach() with per-particle work; the driver refreshes those ghost fields and runs the
//! generic traversal. Under MPI only this class (with the halo, migration and the global
//! reductions it offers) learns about other ranks: it moves particles to their owners at each
//! list build and makes every quantity that decides control flow (search width, list validity,
//! time steps) global.
#pragma once

#include "comm/Communicator.hpp"
#include "comm/Domains.hpp"
#include "comm/GhostExchange.hpp"
#include "core/Box.hpp"
#include "core/ParticleSet.hpp"
#include "core/Profiling.hpp"
#include "core/Select.hpp"
#include "hydro/PassFields.hpp"
#include "neighbors/NeighborLoop.hpp"
#include "neighbors/VerletList.hpp"

#include <string>

namespace billow {

//! Particle state plus the machinery the passes run on.
template <int Dim>
class HydroDriver {
public:
    //! Takes this rank's share of the initial particles (any share: the first list build moves
    //! each to the rank that owns its position). `skin` widens the neighbour-search radius 2h
    //! by (1 + skin); `criterion` is the pair set the scheme's passes need (Gather for
    //! density-only schemes, Symmetric when a pass needs every j with i inside j's support).
    //! The domains are bisected again when the heaviest rank's pair work exceeds `imbalance`
    //! times the mean. `storage` is the neighbour list's form (the same pairs in the same
    //! order either way).
    HydroDriver(const Box<Dim>& box, ParticleSet<Dim> particles, double skin,
                NeighborCriterion criterion = NeighborCriterion::Gather,
                const Communicator& comm = Communicator::world(), double imbalance = 1.1,
                NeighborStorage storage = NeighborStorage::Indices)
        : _box(box), _particles(std::move(particles)), _comm(comm),
          _domains(comm, ParallelOptions{imbalance}), _ghosts(comm),
          _list(skin, criterion, storage) {}

    //! The particles (locals then ghosts).
    ParticleSet<Dim>& particles() { return _particles; }
    //! The particles (locals then ghosts).
    const ParticleSet<Dim>& particles() const { return _particles; }
    //! The box.
    const Box<Dim>& box() const { return _box; }
    //! The current neighbour list (rows: local particles).
    const NeighborList<Dim>& neighbors() const { return _list.list(); }
    //! The ranks.
    const Communicator& comm() const { return _comm; }
    //! The ranks' domains.
    const Decomposition<Dim>& domains() const { return _domains.decomposition(); }
    //! Particles on all ranks.
    long long nGlobal() const { return _comm.sum(_particles.nLocal()); }
    //! Sum over ranks of a local count (all ranks call it).
    long long globalCount(std::size_t local) const {
        return _comm.sum(static_cast<long long>(local));
    }
    //! Global minimum of a local value (all ranks call it).
    double globalMin(double local) const { return _comm.min(local); }

    //! Wraps positions into a periodic box, moves particles to the ranks owning their
    //! positions (bisecting the domains again first if the work is out of balance), reorders
    //! locals by cell, rebuilds the halo plan and the neighbour list for search radius
    //! 2 h (1 + skin) with the scheme's criterion. With `reorder` false the locals keep their
    //! rank and order (per-particle scratch stays valid). Collective.
    void rebuildNeighbors(bool reorder = true);
    //! Keeps the neighbour list while it still holds every pair the current h can need
    //! (Verlet reuse: 2 h_i + 2 max displacement <= search radius of i); else rebuilds it.
    //! Returns whether it rebuilt. Positions are wrapped into the box only on a rebuild.
    bool refreshNeighbors();
    //! Copies the positions and h of the locals to their ghosts (after the caller set them).
    void refreshGhostPositions();
    //! Largest distance a local moved since the list was built.
    double displacement() const { return _list.displacement(); }
    //! Refreshes ghost copies of `fields` from their sources.
    void updateGhosts(FieldMask fields) { _ghosts.forPass(_particles, _box, fields); }
    //! Refreshes the ghost copies of `fields` that the neighbour lists of `rows` hold. On
    //! several ranks only those are exchanged (under block steps, what the active particles
    //! need); on one rank every ghost is copied on the device. Collective.
    void updateGhostsFor(FieldMask fields, const IndexView<>& rows);
    //! Ghost rows the passes received from other ranks so far, one per ghost and field.
    std::size_t ghostRowsReceived() const { return _ghosts.rowsReceived(); }
    //! The rows those exchanges would have moved had each sent every ghost (no subsets).
    std::size_t ghostRowsOfFullExchanges() const { return _ghosts.rowsOfFullExchanges(); }

    //! Sets every View of `pass` from the particles, as its bind() names them; `thermal` is the
    //! scheme's evolved thermal variable, for a pass that names it.
    template <class Pass>
    void bind(Pass& pass, Field thermal = Field::Count) const {
        bindFields(pass, _particles, thermal);
    }

    //! Runs a pass over every local after refreshing the ghost rows of the fields it declares
    //! it reads from neighbours.
    template <class Pass>
    void pass(const std::string& label, const Pass& pass) {
        ScopedRegion region(label);
        updateGhosts(neighbourFields(pass));
        neighborParallelFor<Dim>(label, _list.list(), _particles.x, pass);
        ExecSpace().fence();
    }

    //! Runs a pass over the rows `rows` (indices of locals) only, after refreshing the ghosts
    //! of the fields it reads from neighbours that those rows need.
    template <class Pass>
    void pass(const std::string& label, const Pass& pass, const IndexView<>& rows) {
        ScopedRegion region(label);
        updateGhostsFor(neighbourFields(pass), rows);
        traverse(label, pass, rows);
    }

    //! Runs a pass over `rows` again without refreshing ghosts: the fields it reads from
    //! neighbours are unchanged since the driver last refreshed them (the h iteration's
    //! repeats, which change h of locals alone).
    template <class Pass>
    void again(const std::string& label, const Pass& pass, const IndexView<>& rows) {
        ScopedRegion region(label);
        traverse(label, pass, rows);
    }

    //! Runs f(i) for every local i of `rows`: a scheme's per-particle work.
    template <class F>
    void forEach(const std::string& label, const IndexView<>& rows, const F& f) const {
        forEachIndex(label, rows, f);
    }
    //! Runs f(i) for every local i.
    template <class F>
    void forEachLocal(const std::string& label, const F& f) const {
        Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(0, _particles.nLocal()), f);
    }

    //! Search radius per unit h: the support 2h widened by the skin.
    double searchFactor() const { return _list.searchFactor(); }
    //! h of the locals when the current list was built: their search radii are searchFactor()
    //! times these.
    const ScalarView<>& listSmoothingLengths() const { return _list.buildSmoothingLengths(); }
    //! Positions of the locals when the current list was built.
    VectorView<Dim> listPositions() const { return _list.buildPositions(); }
    //! Whether the list is of the current locals (a checkpoint needs it).
    bool listCurrent() const { return _list.current(); }

    //! Halo width and neighbour-search radius of the current h: 2 max(h) (1 + skin).
    double searchWidth() const;
    //! Bytes this driver keeps allocated: every particle field (locals and ghosts), the
    //! neighbour list and its build state, and the halo plan.
    std::size_t residentBytes() const;

private:
    template <class Pass>
    void traverse(const std::string& label, const Pass& pass, const IndexView<>& rows) {
        neighborParallelFor<Dim>(label, _list.list(), _particles.x, pass,
                                 Kokkos::View<const Index*, MemSpace>(rows));
        ExecSpace().fence();
    }

    Box<Dim> _box;
    ParticleSet<Dim> _particles;
    const Communicator& _comm;
    Domains<Dim> _domains;
    GhostExchange<Dim> _ghosts;
    VerletList<Dim> _list;
};

} // namespace billow
