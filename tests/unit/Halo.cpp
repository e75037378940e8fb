//! \brief Periodic-image halo: ghost positions, copied fields and limits.
#include "comm/Halo.hpp"
#include "support/RandomParticles.hpp"

#include <gtest/gtest.h>

namespace {

using namespace billow;

TEST(Halo, GhostsAreShiftedCopiesWithinTheWidth) {
    auto p = test::makeParticles<2>(500, 5.0, 0.1, 0.2, test::Layout::Random, 3);
    const Box<2> box{{{5.0, 5.0}}, true};
    const double width = 0.6;
    const auto plan = buildHaloPlan(p, box, width);
    updateGhosts(p, box, plan, FieldBit::Position | FieldBit::SmoothingLength | FieldBit::Id);
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.h);
    const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
    const auto source = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.source);
    // Expected count: each particle has (1 + near_lo + near_hi) choices per axis.
    long expected = 0;
    for (Index i = 0; i < p.nLocal(); ++i) {
        long images = 1;
        for (int d = 0; d < 2; ++d)
            images *= 1 + (x(i, d) < width) + (x(i, d) >= box.length[d] - width);
        expected += images - 1;
    }
    ASSERT_EQ(plan.n_ghost, expected);
    for (Index g = 0; g < plan.n_ghost; ++g) {
        const Index k = p.nLocal() + g, s = source(g);
        EXPECT_EQ(id(k), id(s));
        EXPECT_EQ(h(k), h(s));
        bool outside = false;
        for (int d = 0; d < 2; ++d) {
            const double shift = (x(k, d) - x(s, d)) / box.length[d];
            EXPECT_NEAR(shift, std::round(shift), 1e-12);
            EXPECT_GE(x(k, d), -width);
            EXPECT_LT(x(k, d), box.length[d] + width);
            outside = outside || x(k, d) < 0.0 || x(k, d) >= box.length[d];
        }
        EXPECT_TRUE(outside) << "ghost " << g << " lies inside the box";
    }
}

TEST(Halo, OpenBoxHasNoGhosts) {
    auto p = test::makeParticles<3>(100, 1.0, 0.1, 0.1, test::Layout::Random, 1);
    const Box<3> box{{{1.0, 1.0, 1.0}}, false};
    EXPECT_EQ(buildHaloPlan(p, box, 0.3).n_ghost, 0);
}

TEST(Halo, RejectsWidthBeyondTheBox) {
    auto p = test::makeParticles<1>(10, 1.0, 0.1, 0.1, test::Layout::Lattice, 1);
    const Box<1> box{{{1.0}}, true};
    EXPECT_THROW(buildHaloPlan(p, box, 1.5), std::runtime_error);
}

} // namespace
