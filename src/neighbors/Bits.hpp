//! \brief Bit scans on 64-bit words, on the host and on devices.
#pragma once

#include "Macros.hpp"

#include <cstdint>

namespace billow {

//! Position of the lowest set bit of `word` (word != 0).
KOKKOS_INLINE_FUNCTION int lowestSetBit(const std::uint64_t word) {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
    return __ffsll(static_cast<long long>(word)) - 1;
#else
    return __builtin_ctzll(word);
#endif
}

//! Number of set bits of `word`.
KOKKOS_INLINE_FUNCTION int setBits(const std::uint64_t word) {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
    return __popcll(word);
#else
    return __builtin_popcountll(word);
#endif
}

} // namespace billow
