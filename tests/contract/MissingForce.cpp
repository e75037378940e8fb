//! \brief Not part of any build: tests/CMakeLists.txt compiles it in the test
//! contract.missing_member and expects the build to fail with the contract's message naming
//! force(). A copy of the SPH scheme's interface without force().
#include "hydro/SchemeAdapter.hpp"
#include "hydro/sph/SphScheme.hpp"
#include "smoothing/KernelList.hpp"

namespace billow {

namespace {

using Kernel = kernels::SmoothingKernel<kernels::CubicSplineDef, 1>;
using Sph = SphScheme<Kernel, false>;

// Everything SphScheme has but force().
struct WithoutForce : private Sph {
    using Sph::criterion;
    using Sph::dim;
    using Sph::KernelType;
    using Sph::Params;
    using Sph::Sph;
    using Sph::variant;

    using Sph::density;
    using Sph::fields;
    using Sph::firstBadState;
    using Sph::ghostFields;
    using Sph::initialise;
    using Sph::predict;
    using Sph::restartState;
    using Sph::restoreState;
    using Sph::thermalField;
    using Sph::thermodynamics;
    using Sph::wakeUp;
};

} // namespace

template AnyScheme makeScheme<WithoutForce>(const SchemeParams&);

} // namespace billow
