//! \brief Build and run-time configuration report.
#include "app/BuildInfo.hpp"

#include "core/Types.hpp"
#include "neighbors/PairLanes.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <string>

#ifndef BILLOW_VERSION
#define BILLOW_VERSION "unknown"
#endif

namespace billow {

std::vector<std::pair<std::string, std::string>> buildInfo() {
    std::vector<std::pair<std::string, std::string>> info;
    info.emplace_back("Name", "billow");
    info.emplace_back("Version", BILLOW_VERSION);
    const int kv = KOKKOS_VERSION;
    info.emplace_back("Kokkos", std::to_string(kv / 10000) + "." + std::to_string(kv / 100 % 100) +
                                    "." + std::to_string(kv % 100));
    std::string backends;
#ifdef KOKKOS_ENABLE_SERIAL
    backends += "Serial ";
#endif
#ifdef KOKKOS_ENABLE_OPENMP
    backends += "OpenMP ";
#endif
#ifdef KOKKOS_ENABLE_CUDA
    backends += "CUDA ";
#endif
#ifdef KOKKOS_ENABLE_HIP
    backends += "HIP ";
#endif
    if (!backends.empty())
        backends.pop_back();
    info.emplace_back("Backends", backends);
    info.emplace_back("ExecutionSpace", ExecSpace::name());
    info.emplace_back("Concurrency", std::to_string(ExecSpace().concurrency()));
    unsigned major = 0, minor = 0, release = 0;
    H5get_libversion(&major, &minor, &release);
    info.emplace_back("HDF5", std::to_string(major) + "." + std::to_string(minor) + "." +
                                  std::to_string(release));
#ifdef H5_HAVE_PARALLEL
    info.emplace_back("HDF5Parallel", "yes");
#else
    info.emplace_back("HDF5Parallel", "no");
#endif
    int mpi_version = 0, mpi_subversion = 0; // callable before MPI_Init
    MPI_Get_version(&mpi_version, &mpi_subversion);
    info.emplace_back("MPI", std::to_string(mpi_version) + "." + std::to_string(mpi_subversion));
    // Neighbours per lane block of the pair loops (1: one pair at a time).
    info.emplace_back("PairLanes", std::to_string(BILLOW_PAIR_LANES));
    return info;
}

} // namespace billow
