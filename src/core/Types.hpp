//! \brief Execution and memory spaces, and the View types every part of billow shares.
#pragma once

#include <Kokkos_Core.hpp>

#include <cstdint>

namespace billow {

//! Where billow's kernels run: Kokkos' default (CUDA/HIP if enabled, else OpenMP, else Serial).
using ExecSpace = Kokkos::DefaultExecutionSpace;
//! Where particle data lives: the execution space's own memory.
using MemSpace = ExecSpace::memory_space;

//! Particle index type (local and ghost particles of one rank).
using Index = int;
//! Global particle identifier, as in Gadget's ParticleIDs.
using ParticleId = std::int64_t;

//! One double per particle, in memory space `Space`.
template <class Space = MemSpace>
using ScalarView = Kokkos::View<double*, Space>;
//! Dim doubles per particle (positions, velocities).
template <int Dim, class Space = MemSpace>
using VectorView = Kokkos::View<double* [Dim], Space>;
//! One index per entry.
template <class Space = MemSpace>
using IndexView = Kokkos::View<Index*, Space>;

} // namespace billow
