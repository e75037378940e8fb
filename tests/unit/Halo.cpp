//! \brief Periodic-image halo: ghost positions, copied fields and limits.
#include "comm/Halo.hpp"
#include "support/RandomParticles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

using namespace billow;

// The message of the std::logic_error that `call` throws; empty if it throws none.
template <class Call>
std::string logicErrorOf(const Call& call) {
    try {
        call();
    } catch (const std::logic_error& e) {
        return e.what();
    }
    return "";
}

// view(i) = 1 + i for the first n rows (a device lambda may not sit in a TEST body for nvcc).
template <class View>
void fillOnePlusIndex(const View& view, Index n) {
    Kokkos::parallel_for(
        "billow::test::fillOnePlusIndex", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i) { view(i) = 1.0 + i; });
}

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

TEST(Halo, OnlyGhostFieldsHaveGhostRows) {
    // Density is read from neighbours, the acceleration is not: only the first gets ghost rows.
    auto p = test::makeParticles<2>(400, 4.0, 0.1, 0.2, test::Layout::Random, 5,
                                    Field::Density | Field::Acceleration, Field::Density);
    EXPECT_TRUE(p.ghostFields().has(kCoreFields | Field::Density));
    EXPECT_FALSE(p.ghostFields().has(Field::Acceleration));
    fillOnePlusIndex(p.single(Field::Density), p.nLocal());
    const Box<2> box{{{4.0, 4.0}}, true};
    const auto plan = buildHaloPlan(p, box, 0.5);
    ASSERT_GT(plan.n_ghost, 0);
    updateGhosts(p, box, plan, kCoreFields | Field::Density);
    ASSERT_GE(p.single(Field::Density).extent(0), static_cast<std::size_t>(p.nTotal()));
    EXPECT_EQ(p.vector(Field::Acceleration).extent(0), static_cast<std::size_t>(p.nLocal()));
    const auto rho_host =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.single(Field::Density));
    const auto source = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.source);
    for (Index g = 0; g < plan.n_ghost; ++g)
        EXPECT_EQ(rho_host(p.nLocal() + g), 1.0 + source(g)) << "ghost " << g;
    const std::string unghosted =
        logicErrorOf([&] { updateGhosts(p, box, plan, Field::Acceleration); });
    EXPECT_NE(unghosted.find("Acceleration"), std::string::npos) << unghosted;
    EXPECT_NE(unghosted.find("no ghost rows"), std::string::npos) << unghosted;
    const std::string missing = logicErrorOf([&] { updateGhosts(p, box, plan, Field::Pressure); });
    EXPECT_NE(missing.find("Pressure"), std::string::npos) << missing;
    EXPECT_NE(missing.find("not allocated"), std::string::npos) << missing;
}

TEST(Halo, NearestImageDimensionsHaveNoShiftedCopies) {
    auto p = test::makeParticles<2>(500, 5.0, 0.1, 0.2, test::Layout::Random, 3);
    const Box<2> box{{{5.0, 5.0}}, true};
    const double width = 0.6;
    // The neighbour search takes nearest images along both dimensions: one rank needs no ghost.
    EXPECT_EQ(buildHaloPlan(p, box, width, 3u).n_ghost, 0);
    // Along x only: the ghosts are the images shifted along y, each once.
    const auto plan = buildHaloPlan(p, box, width, 1u);
    updateGhosts(p, box, plan, FieldBit::Position);
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
    const auto source = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.source);
    long expected = 0;
    for (Index i = 0; i < p.nLocal(); ++i)
        expected += (x(i, 1) < width) + (x(i, 1) >= box.length[1] - width);
    ASSERT_EQ(plan.n_ghost, expected);
    for (Index g = 0; g < plan.n_ghost; ++g) {
        const Index k = p.nLocal() + g, s = source(g);
        EXPECT_EQ(x(k, 0), x(s, 0)) << "ghost " << g << " is shifted along x";
        EXPECT_NEAR(std::abs(x(k, 1) - x(s, 1)), box.length[1], 1e-12) << "ghost " << g;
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
