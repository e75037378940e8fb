//! \brief The ghost exchange of a run: the halo plan of the current list build and the copies
//! the passes ask for, with the rows they received (the halo line of a run's report).
#pragma once

#include "comm/Halo.hpp"

#include <cstddef>
#include <functional>

namespace billow {

//! The halo plan and the ghost copies made with it.
template <int Dim>
class GhostExchange {
public:
    //! Ghosts exchanged among the ranks of `comm`.
    explicit GhostExchange(const Communicator& comm) : _comm(comm) {}

    //! Plans the ghosts of `particles`' locals for halo width `width` (buildHaloPlan).
    void plan(const ParticleSet<Dim>& particles, const Box<Dim>& box, double width,
              const Decomposition<Dim>& domains, unsigned nearest_images);
    //! Drops the plan: its indices are of locals that migration replaced.
    void forget() { _plan = HaloPlan<Dim>{}; }
    //! The plan.
    const HaloPlan<Dim>& halo() const { return _plan; }

    //! Copies `fields` to every ghost: the list's own refresh of positions and h, not counted
    //! among the passes' rows.
    void refresh(ParticleSet<Dim>& particles, const Box<Dim>& box, FieldMask fields) const;
    //! Copies the fields a pass reads from neighbours to every ghost, counting the rows.
    void forPass(ParticleSet<Dim>& particles, const Box<Dim>& box, FieldMask fields);
    //! Copies the fields a pass over `n_rows` rows reads to the ghosts those rows need: on
    //! several ranks only the ghosts `flag_ghosts(needed)` flags (one int per ghost), on one
    //! every ghost on the device. Collective.
    void forRows(ParticleSet<Dim>& particles, const Box<Dim>& box, FieldMask fields,
                 std::size_t n_rows,
                 const std::function<void(const Kokkos::View<int*, MemSpace>&)>& flag_ghosts);

    //! Ghost rows the passes received from other ranks so far, one per ghost and field.
    std::size_t rowsReceived() const { return _rows_received; }
    //! The rows those exchanges would have moved had each sent every ghost (no subsets).
    std::size_t rowsOfFullExchanges() const { return _rows_full; }
    //! Bytes the plan keeps allocated.
    std::size_t bytes() const;

private:
    const Communicator& _comm;
    HaloPlan<Dim> _plan;
    std::size_t _rows_received = 0;
    std::size_t _rows_full = 0;
};

} // namespace billow
