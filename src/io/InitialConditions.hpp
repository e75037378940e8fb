//! \brief Reads initial conditions in the Gadget/SWIFT HDF5 IC layout, with full validation.
#pragma once

#include "comm/Communicator.hpp"
#include "core/ParticleData.hpp"

#include <string>
#include <vector>

namespace billow::io {

//! Reads `/Header` and `/PartType0` of `path` for a `dimension`-D run. Required:
//! Coordinates (N x 3), Masses (N), InternalEnergy (N); optional: Velocities (N x 3, default 0),
//! SmoothingLength (N), ParticleIDs (N, default 1..N), Header BoxSize (scalar or per dimension),
//! Header Dimension (must match when present). Every problem throws InputError naming the file,
//! the dataset and what was expected. With several ranks the read is parallel: every rank
//! calls it and reads its share of the rows (Rows::share), and a bad value in any share fails
//! every rank.
ParticleData readInitialConditions(const std::string& path, int dimension,
                                   const Communicator& comm = Communicator::self());

//! A billow (or Gadget) snapshot: readInitialConditions plus the datasets named in `extras`
//! that the file has (e.g. Density, Pressure), as ParticleData::extra.
ParticleData readSnapshot(const std::string& path, int dimension,
                          const std::vector<std::string>& extras,
                          const Communicator& comm = Communicator::self());

//! Checks sizes and finiteness of host particle data from any source; throws InputError
//! prefixed with `source`, naming particles by their place in the whole set (offset + k).
void validateParticles(const ParticleData& p, const std::string& source);

} // namespace billow::io
