//! \brief Portability macros for host and device code (kernels/ and src/).
#pragma once

#include <Kokkos_Macros.hpp>

//! Marks a function callable from host and device code.
#define BILLOW_FUNCTION KOKKOS_INLINE_FUNCTION

//! Marks a host and device function the compiler should not inline (a hint on devices).
#if defined(__CUDACC__) || defined(__HIPCC__)
#define BILLOW_NOINLINE_FUNCTION __noinline__ KOKKOS_FUNCTION
#else
#define BILLOW_NOINLINE_FUNCTION __attribute__((noinline)) KOKKOS_FUNCTION
#endif
