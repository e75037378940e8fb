//! \brief The one list of smoothing kernels: adding a kernel is its file and one entry here. The
//! list is the deck's kernel names (hydro.kernel, in this order), the default of CMake's
//! BILLOW_KERNELS (CMakeLists.txt reads the AllKernelDefs line) and the typed property tests'
//! cases (tests/unit/SmoothingKernels.cpp).
#pragma once

#include "smoothing/CubicSpline.hpp"
#include "smoothing/QuinticSpline.hpp"
#include "smoothing/SmoothingKernel.hpp"
#include "smoothing/Wendland.hpp"

namespace billow::kernels {

//! Compile-time list of kernel definitions.
template <class... Defs>
struct KernelDefList {};

//! Every kernel selectable with `hydro.kernel`. Keep it one `KernelDefList<...>` of type names:
//! CMake reads it.
using AllKernelDefs =
    KernelDefList<CubicSplineDef, QuinticSplineDef, WendlandC2Def, WendlandC4Def, WendlandC6Def>;

} // namespace billow::kernels
