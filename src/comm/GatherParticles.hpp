//! \brief Host particles across ranks: each rank's starting slice, and every rank's particles
//! gathered on rank 0 in ID order (what one snapshot file holds).
#pragma once

#include "comm/Communicator.hpp"
#include "io/ParticleData.hpp"

namespace billow {

//! The union of every rank's `local` particles on rank 0, sorted by ID, so that a snapshot is
//! the same file whatever the rank count and particle order. Other ranks get an empty set with
//! the same metadata (dimension, box, time, dataset names).
io::ParticleData gatherParticles(const io::ParticleData& local, const Communicator& comm);

//! This rank's contiguous slice of `all` (rank r of R takes [r N / R, (r + 1) N / R)): the
//! starting share before the first migration.
io::ParticleData rankShare(const io::ParticleData& all, const Communicator& comm);

} // namespace billow
