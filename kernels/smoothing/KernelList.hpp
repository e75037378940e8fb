//! \brief The list of smoothing kernels billow builds; adding a kernel is one line here.
#pragma once

#include "smoothing/CubicSpline.hpp"
#include "smoothing/QuinticSpline.hpp"
#include "smoothing/SmoothingKernel.hpp"
#include "smoothing/Wendland.hpp"

namespace billow::kernels {

//! Compile-time list of kernel definitions.
template <class... Defs>
struct KernelDefList {};

//! Every kernel selectable with `hydro.kernel`.
using AllKernelDefs =
    KernelDefList<CubicSplineDef, QuinticSplineDef, WendlandC2Def, WendlandC4Def, WendlandC6Def>;

} // namespace billow::kernels
