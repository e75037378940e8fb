//! \brief The validation harness: runs a deck in-process (as `billow run` would) and reads back
//! its final snapshot and diagnostics, so physics tests compare full runs against exact
//! solutions.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace billow::test {

//! The particle data of one snapshot (vectors as N x 3, row-major).
struct SnapshotData {
    double time = 0.0;                                  //!< /Header Time
    std::vector<double> x, v;                           //!< positions and velocities
    std::map<std::string, std::vector<double>> scalars; //!< Masses, Density, Pressure, ...

    //! Number of particles.
    std::size_t size() const { return x.size() / 3; }
    //! A scalar dataset; throws when the snapshot lacks it.
    const std::vector<double>& operator[](const std::string& name) const;
};

//! Reads every per-particle dataset of a snapshot written by billow.
SnapshotData readSnapshot(const std::string& path);

//! One run's results.
struct SceneRun {
    std::string directory;                                  //!< output directory
    SnapshotData final;                                     //!< last snapshot
    std::vector<std::map<std::string, double>> diagnostics; //!< diagnostics.csv rows
    double seconds = 0.0;                                   //!< wall time of the run
};

//! Runs deck file `deck` (relative paths from the source tree's inputs/) with `--set`
//! overrides into a fresh directory under the test's working directory.
SceneRun runScene(const std::string& deck, const std::vector<std::string>& overrides,
                  const std::string& tag);

//! The rows of a CSV file with a header line, by column name.
std::vector<std::map<std::string, double>> readCsv(const std::string& path);

//! khi_summary.csv of a run directory (analysis.khi), by quantity.
std::map<std::string, double> readKhiSummary(const std::string& directory);

//! Path of a deck under the source tree's inputs/.
std::string inputPath(const std::string& relative);

} // namespace billow::test
