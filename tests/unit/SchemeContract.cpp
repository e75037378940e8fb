//! \brief The scheme contract's compile-time check (src/hydro/SchemeContract.hpp): the schemes
//! meet it, and its detectors see a member that is missing or has the wrong signature.
#include "hydro/SchemeContract.hpp"
#include "hydro/mfm/MfmScheme.hpp"
#include "hydro/sph/SphScheme.hpp"
#include "smoothing/KernelList.hpp"

#include <gtest/gtest.h>

namespace {

using namespace billow;
using Kernel = kernels::SmoothingKernel<kernels::CubicSplineDef, 2>;
using Sph = SphScheme<Kernel, true, true>;
using Mfm = MfmScheme<Kernel, kernels::riemann::ExactSolver, true>;

// SPH's interface with force() taking other arguments, and without restoreState().
struct WrongForce : private SphScheme<Kernel, false> {
    using Base = SphScheme<Kernel, false>;
    using Base::density;
    using Base::dim;
    using Base::KernelType;
    void force(HydroDriver<dim>&) {}
};

TEST(SchemeContract, TheSchemesMeetIt) {
    EXPECT_TRUE(checkSchemeContract<Sph>());
    EXPECT_TRUE(checkSchemeContract<Mfm>());
    EXPECT_FALSE(exchangesReactions<Sph>());
    EXPECT_TRUE(exchangesReactions<Mfm>());
}

TEST(SchemeContract, DetectorsSeeMissingAndMistypedMembers) {
    EXPECT_TRUE(billow::Impl::HasDensity<WrongForce>::value);
    EXPECT_FALSE(billow::Impl::HasForce<WrongForce>::value);
    EXPECT_FALSE(billow::Impl::HasRestoreState<WrongForce>::value);
    EXPECT_FALSE(billow::Impl::HasParams<WrongForce>::value);
    EXPECT_TRUE(billow::Impl::HasForce<Sph>::value);
    EXPECT_TRUE(billow::Impl::HasReactions<Mfm>::value);
    EXPECT_FALSE(billow::Impl::HasReactions<Sph>::value);
}

} // namespace
