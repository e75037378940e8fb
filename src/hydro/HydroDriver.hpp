//! \brief Owns the particles, halo and neighbour list of a run, and launches schemes' passes.
//!
//! Schemes call pass() with a pair functor and the fields it reads from ghosts; the driver
//! refreshes those ghost fields and runs the generic traversal. Under MPI only this class (with
//! the halo, migration and the global reductions it offers) learns about other ranks: it owns
//! the decomposition, moves particles to their owners at each list build, and makes every
//! quantity that decides control flow (search width, list validity, time steps) global.
#pragma once

#include "comm/Communicator.hpp"
#include "comm/Decomposition.hpp"
#include "comm/Halo.hpp"
#include "core/Box.hpp"
#include "core/ParticleSet.hpp"
#include "core/Profiling.hpp"
#include "io/ParticleData.hpp"
#include "neighbors/NeighborLoop.hpp"

#include <array>
#include <string>

namespace billow {

//! Global totals of the conserved quantities (deterministic sums).
struct Totals {
    double mass = 0.0;                //!< sum m
    double kinetic = 0.0;             //!< sum m v^2 / 2
    double internal = 0.0;            //!< sum m u
    std::array<double, 3> momentum{}; //!< sum m v (unused components zero)
};

//! Particle state plus the machinery the passes run on.
template <int Dim>
class HydroDriver {
public:
    //! Takes the initial particles; `skin` widens the neighbour-search radius 2h by (1 + skin);
    //! `criterion` is the pair set the scheme's passes need (Gather for density-only schemes,
    //! Symmetric when a pass needs every j with i inside j's support).
    //! `particles` are this rank's share of the initial particles (any share: the first
    //! list build moves each to the rank that owns its position). The domains are bisected
    //! again when the heaviest rank's pair work exceeds `imbalance` times the mean. `storage`
    //! is the neighbour list's form (the same pairs in the same order either way).
    HydroDriver(const Box<Dim>& box, ParticleSet<Dim> particles, double skin,
                NeighborCriterion criterion = NeighborCriterion::Gather,
                const Communicator& comm = Communicator::world(), double imbalance = 1.1,
                NeighborStorage storage = NeighborStorage::Indices);

    //! The particles (locals then ghosts).
    ParticleSet<Dim>& particles() { return _particles; }
    //! The particles (locals then ghosts).
    const ParticleSet<Dim>& particles() const { return _particles; }
    //! The box.
    const Box<Dim>& box() const { return _box; }
    //! The current neighbour list (rows: local particles).
    const NeighborList<Dim>& neighbors() const { return _neighbors; }
    //! The ranks.
    const Communicator& comm() const { return _comm; }
    //! The ranks' domains.
    const Decomposition<Dim>& domains() const { return _domains; }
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
    //! Bisects the domains again if the work is out of balance (or was never split), then
    //! migrates the locals to their owners. Called by rebuildNeighbors; public only because
    //! CUDA's extended lambdas may not live in private member functions.
    void distribute();
    //! Keeps the neighbour list while it still holds every pair the current h can need
    //! (Verlet reuse: 2 h_i + 2 max displacement <= search radius of i); else rebuilds it.
    //! Returns whether it rebuilt. Positions are wrapped into the box only on a rebuild.
    bool refreshNeighbors();
    //! Largest distance a local moved since the list was built.
    double displacement() const { return _displacement; }
    //! Refreshes ghost copies of `fields` from their sources.
    void updateGhosts(FieldMask fields);
    //! Refreshes the ghost copies of `fields` that the neighbour lists of `rows` hold. On
    //! several ranks only those are exchanged (under block steps, what the active particles
    //! need); on one rank every ghost is copied on the device. Collective.
    void updateGhostsFor(FieldMask fields, const IndexView<>& rows);
    //! Ghost rows received from other ranks so far, one per ghost and field exchanged.
    std::size_t ghostRowsReceived() const { return _ghost_rows_received; }
    //! The rows those exchanges would have moved had each sent every ghost (no subsets).
    std::size_t ghostRowsOfFullExchanges() const { return _ghost_rows_full; }
    //! x += v dt for local particles.
    void drift(double dt);

    //! Runs a pass over the neighbour list after refreshing the ghost fields it reads.
    template <class Pass>
    void pass(const std::string& label, FieldMask ghost_fields, const Pass& pass) {
        ScopedRegion region(label);
        updateGhosts(ghost_fields);
        neighborParallelFor<Dim>(label, _neighbors, _particles.x, pass);
        ExecSpace().fence();
    }

    //! Runs a pass over the rows `rows` (indices of locals) only.
    template <class Pass>
    void pass(const std::string& label, FieldMask ghost_fields, const Pass& pass,
              const IndexView<>& rows) {
        ScopedRegion region(label);
        updateGhostsFor(ghost_fields, rows);
        neighborParallelFor<Dim>(label, _neighbors, _particles.x, pass,
                                 Kokkos::View<const Index*, MemSpace>(rows));
        ExecSpace().fence();
    }

    //! Search radius per unit h: the support 2h widened by the skin.
    double searchFactor() const { return 2.0 * (1.0 + _skin); }
    //! h of the locals when the current list was built: their search radii are searchFactor()
    //! times these.
    const ScalarView<>& listSmoothingLengths() const { return _h_built; }
    //! Positions of the locals when the current list was built.
    VectorView<Dim> listPositions() const;

    //! Halo width and neighbour-search radius of the current h: 2 max(h) (1 + skin).
    double searchWidth() const;
    //! Smallest h and largest |v| of the locals.
    std::array<double, 2> minHMaxSpeed() const;
    //! Mass, energies and momentum of all particles (summed per rank, then in rank order).
    Totals totals() const;
    //! This rank's locals on the host (the snapshot layout, with the allocated scalar fields;
    //! orderById makes a file's blocks of them). A `checkpoint` keeps the positions as they are
    //! (unwrapped between list builds) and adds the list's state: ListPositions and
    //! ListSmoothingLength, the x and h it was built from.
    io::ParticleData toHost(double time, bool checkpoint = false) const;
    //! Sets every field of the locals from `share` (this rank's rows of a checkpoint, which
    //! are its locals; sorted by ID, ascending across ranks), each local finding its row by
    //! ID. Throws InputError naming `source` if a
    //! field the scheme allocates is missing. Then rebuilds the neighbour list from the saved
    //! ListPositions and ListSmoothingLength, so that it is the list the checkpointed run held
    //! (the same rows, in the same order), migrating particles to their owners, and sets x
    //! and h back to their current values, fetched by ID from the ranks that read them.
    //! Collective.
    void restore(const io::ParticleData& share, const std::string& source);
    //! Bytes this driver keeps allocated: every particle field (locals and ghosts), the
    //! neighbour list and the search bookkeeping (positions and h at the last build).
    std::size_t residentBytes() const;

private:
    Box<Dim> _box;
    ParticleSet<Dim> _particles;
    double _skin;
    NeighborCriterion _criterion;
    const Communicator& _comm;
    double _imbalance;
    NeighborStorage _storage;
    Decomposition<Dim> _domains;
    bool _decomposed = false;
    HaloPlan<Dim> _halo;
    std::size_t _ghost_rows_received = 0;
    std::size_t _ghost_rows_full = 0;
    NeighborList<Dim> _neighbors;
    bool _list_current = false; // the list is of the current locals (none migrated since)
    VectorView<Dim> _x_built;   // the build's positions, but for a Cells list (it keeps them)
    ScalarView<> _h_built;      // h when the list was built: its radii are 2 h (1 + skin)
    double _displacement = 0.0;
};

//! Builds a ParticleSet from host data (allocating `fields`, those of `ghost_fields` with ghost
//! rows), with h from `hydro.neighbours` where the data has none: h = hForNeighbours(N_ngb,
//! local number density of a uniform fill).
template <int Dim>
ParticleSet<Dim> particlesFromHost(const io::ParticleData& data, FieldMask fields,
                                   FieldMask ghost_fields, double default_h);

} // namespace billow
