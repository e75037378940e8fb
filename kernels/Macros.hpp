//! \brief Portability macros for header-only device code in kernels/.
#pragma once

#include <Kokkos_Macros.hpp>

//! Marks a function callable from host and device code.
#define BILLOW_FUNCTION KOKKOS_INLINE_FUNCTION
