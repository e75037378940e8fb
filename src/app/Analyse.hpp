//! \brief `billow analyse OUTDIR`: the KHI diagnostics from a run's snapshots.
#pragma once

#include <string>
#include <vector>

namespace billow {

//! Reads OUTDIR/run.yaml (with `overrides` applied to its analysis section) and every
//! OUTDIR/snapshot_*.hdf5 in order, writes the khi_*.csv files into OUTDIR and prints the
//! summary; returns the exit status.
int analyseRun(const std::string& directory, const std::vector<std::string>& overrides);

} // namespace billow
