//! \brief What this binary was built with: version, Kokkos, back ends, HDF5, MPI.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace billow {

//! Key-value pairs stored under /Code in snapshots and printed by `billow info`.
std::vector<std::pair<std::string, std::string>> buildInfo();

} // namespace billow
