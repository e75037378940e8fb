//! \brief How many neighbours the pair loops' lane form (NeighborLoop.hpp) takes at a time on the
//! host: BILLOW_PAIR_LANES.
#pragma once

#include <Kokkos_Macros.hpp>

// The lanes pay where the target has vector gathers (AVX2, AVX-512, SVE: j's fields are
// scattered over memory); without them (SSE2, the x86-64 baseline) they cost more than they
// save, so there one pair at a time (docs/performance-log.md has the measurements). A build for a
// GPU takes one pair at a time everywhere: the value is a template argument of the traversal, which
// both of the device compiler's passes must instantiate alike, and a device pass need not see the
// host's instruction-set macros. Inside the traversal a device thread takes one pair at a time
// anyway.
#if !defined(BILLOW_PAIR_LANES)
#if defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ENABLE_HIP) || defined(KOKKOS_ENABLE_SYCL)
#define BILLOW_PAIR_LANES 1
#elif defined(__AVX2__) || defined(__AVX512F__) || defined(__ARM_FEATURE_SVE)
#define BILLOW_PAIR_LANES 32
#else
#define BILLOW_PAIR_LANES 1
#endif
#endif
