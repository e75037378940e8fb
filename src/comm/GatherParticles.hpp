//! \brief Host particles across ranks: each rank's starting slice, the ID-ordered blocks a
//! parallel snapshot is written from, every rank's particles gathered on rank 0, and rows
//! fetched by particle ID.
#pragma once

#include "comm/Communicator.hpp"
#include "core/ParticleData.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace billow {

//! This rank's block of the union of every rank's `local` particles in ID order: rank r of R
//! holds the IDs in the r-th of R equal ranges of [min ID, max ID], sorted, so the blocks in
//! rank order are the whole set sorted by ID. Sets `offset` (the block's first row in that
//! order) and `total`. A snapshot written from these blocks is the same file on any rank
//! count. The ranges balance the blocks when IDs are dense, as billow's are. Takes `local` by
//! value: a caller that moves it in (a snapshot's staging) holds one host copy of the
//! particles, not three.
ParticleData orderById(ParticleData local, const Communicator& comm);

//! The union of every rank's `local` particles on rank 0, sorted by ID (the analysis of a
//! snapshot needs it whole). Other ranks get an empty set with the same metadata (dimension,
//! box, time, dataset names).
ParticleData gatherParticles(const ParticleData& local, const Communicator& comm);

//! This rank's contiguous slice of `all` (rank r of R takes [r N / R, (r + 1) N / R)): the
//! starting share before the first migration.
ParticleData rankShare(const ParticleData& all, const Communicator& comm);

//! An ID that occurs more than once in the union of every rank's `ids`, if any (the same on
//! every rank).
std::optional<std::int64_t> duplicateId(const std::vector<std::int64_t>& ids,
                                        const Communicator& comm);

//! For each of `wanted`, its row of `table` (`columns` doubles per row of `slice_ids`), where
//! each rank holds the rows of `slice_ids`: sorted, and ascending across ranks in rank order
//! (as a parallel read of an ID-sorted file leaves them). Throws std::runtime_error on every
//! rank if an ID is on no rank.
std::vector<double> fetchById(const std::vector<std::int64_t>& wanted,
                              const std::vector<std::int64_t>& slice_ids,
                              const std::vector<double>& table, int columns,
                              const Communicator& comm);

} // namespace billow
