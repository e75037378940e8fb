//! \brief Owns the particles, halo and neighbour list of a run, and launches schemes' passes.
//!
//! Schemes call pass() with a pair functor and the fields it reads from ghosts; the driver
//! refreshes those ghost fields and runs the generic traversal. Under MPI only this class (and
//! the halo) learn about other ranks.
#pragma once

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
    HydroDriver(const Box<Dim>& box, ParticleSet<Dim> particles, double skin,
                NeighborCriterion criterion = NeighborCriterion::Gather);

    //! The particles (locals then ghosts).
    ParticleSet<Dim>& particles() { return _particles; }
    //! The particles (locals then ghosts).
    const ParticleSet<Dim>& particles() const { return _particles; }
    //! The box.
    const Box<Dim>& box() const { return _box; }
    //! The current neighbour list (rows: local particles).
    const NeighborList<>& neighbors() const { return _neighbors; }

    //! Wraps positions into a periodic box, reorders locals by cell, rebuilds the halo plan and
    //! the neighbour list for search radius 2 h (1 + skin) with the scheme's criterion.
    //! With `reorder` false the locals keep their order (per-particle scratch stays valid).
    void rebuildNeighbors(bool reorder = true);
    //! Keeps the neighbour list while it still holds every pair the current h can need
    //! (Verlet reuse: 2 h_i + 2 max displacement <= search radius of i); else rebuilds it.
    //! Returns whether it rebuilt. Positions are wrapped into the box only on a rebuild.
    bool refreshNeighbors();
    //! Largest distance a local moved since the list was built.
    double displacement() const { return _displacement; }
    //! Refreshes ghost copies of `fields` from their sources.
    void updateGhosts(FieldMask fields);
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
        updateGhosts(ghost_fields);
        neighborParallelFor<Dim>(label, _neighbors, _particles.x, pass,
                                 Kokkos::View<const Index*, MemSpace>(rows));
        ExecSpace().fence();
    }

    //! Neighbour-search radius per particle of the current list (locals and ghosts).
    const ScalarView<>& searchRadius() const { return _radius; }

    //! Halo width and neighbour-search radius of the current h: 2 max(h) (1 + skin).
    double searchWidth() const;
    //! Smallest h and largest |v| of the locals.
    std::array<double, 2> minHMaxSpeed() const;
    //! Mass, energies and momentum of the locals.
    Totals totals() const;
    //! Copies locals to the host in the snapshot layout, with the allocated scalar fields.
    io::ParticleData toHost(double time) const;
    //! Bytes this driver keeps allocated: every particle field (locals and ghosts), the
    //! neighbour list and the search bookkeeping (radii, positions at the last build).
    std::size_t residentBytes() const;

private:
    // Search radius per unit h: the support 2h widened by the skin.
    double searchFactor() const { return 2.0 * (1.0 + _skin); }

    Box<Dim> _box;
    ParticleSet<Dim> _particles;
    double _skin;
    NeighborCriterion _criterion;
    HaloPlan<Dim> _halo;
    NeighborList<> _neighbors;
    ScalarView<> _radius;
    VectorView<Dim> _x_built;
    double _displacement = 0.0;
};

//! Builds a ParticleSet from host data (allocating `fields`), with h from `hydro.neighbours`
//! where the data has none: h = hForNeighbours(N_ngb, local number density of a uniform fill).
template <int Dim>
ParticleSet<Dim> particlesFromHost(const io::ParticleData& data, FieldMask fields,
                                   double default_h);

} // namespace billow
