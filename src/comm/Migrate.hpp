//! \brief Migration: locals that left this rank's domain move to their new owner, with every
//! field they carry.
#pragma once

#include "comm/Communicator.hpp"
#include "core/ParticleSet.hpp"

namespace billow {

//! Sends each local i with owner(i) != this rank to that rank. The locals that stay keep their
//! order; the arrivals follow, in source-rank order and then in the sender's order, so the
//! result is deterministic. Drops the ghosts. Returns the number of particles sent.
template <int Dim>
Index migrate(ParticleSet<Dim>& particles, const IndexView<>& owner, const Communicator& comm);

} // namespace billow
