//! \brief Neighbour-build rate (cell sort + halo + list) on a jittered 3D lattice.
#include "comm/Halo.hpp"
#include "neighbors/NeighborList.hpp"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
    Kokkos::ScopeGuard kokkos(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
