//! \brief Gadget-layout HDF5 snapshots (readable by yt's Gadget frontend and by billow as ICs).
#pragma once

#include "comm/Communicator.hpp"
#include "core/ParticleData.hpp"

#include <string>
#include <utility>
#include <vector>

namespace billow::io {

//! What a snapshot records besides the particles.
struct SnapshotMeta {
    std::string deck_yaml;                                   //!< resolved deck as YAML text
    std::vector<std::pair<std::string, std::string>> params; //!< flattened "section.key" values
    std::vector<std::pair<std::string, std::string>> code;   //!< /Code attributes
    //! A restart file's /Restart attributes (the time loop's state as text, exact for
    //! doubles); empty for a snapshot. docs/parallel.md lists them.
    std::vector<std::pair<std::string, std::string>> restart;
    std::string restart_diagnostics; //!< diagnostics.csv rows so far (/Restart/Diagnostics)
};

//! Writes `particles` to `path` atomically (temporary name, then rename). With several ranks
//! it is one collective parallel-HDF5 write: every rank calls it with its part, which goes to
//! rows [offset, offset + size) of each dataset (orderById gives each rank its block of the
//! ID order); the file gets rank 0's `meta`.
void writeSnapshot(const std::string& path, const ParticleData& particles, const SnapshotMeta& meta,
                   const Communicator& comm = Communicator::self());

//! "snapshot_0007.hdf5" for index 7.
std::string snapshotName(int index);

} // namespace billow::io
