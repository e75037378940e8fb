//! \brief Reading a restart file's own parts: the deck it ran and the time loop's state. The
//! particles are read like a snapshot's (readSnapshot); the writer is writeSnapshot with
//! SnapshotMeta::restart set.
#pragma once

#include <map>
#include <string>

namespace billow::io {

//! What a restart file holds besides the particles.
struct RestartState {
    std::string deck_yaml;                     //!< the resolved deck of the run
    std::map<std::string, std::string> values; //!< /Restart attributes
    std::string diagnostics;                   //!< diagnostics.csv rows so far

    //! The value of `key` as a number; throws InputError naming `path` if it is missing or not
    //! a number.
    double number(const std::string& path, const std::string& key) const;
};

//! Reads `path`'s /Parameters yaml and /Restart group. Throws InputError, naming the file and
//! what is wrong, for a missing, truncated or non-HDF5 file and for a snapshot that is not a
//! restart file.
RestartState readRestartState(const std::string& path);

} // namespace billow::io
