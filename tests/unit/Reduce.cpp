//! \brief The deterministic sum: correct, and independent of how Kokkos schedules the blocks.
#include "core/Reduce.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace billow;

TEST(DeterministicSum, MatchesCompensatedHostSum) {
    const Index n = 100003; // not a multiple of the block length
    ScalarView<> values("values", n);
    auto host = Kokkos::create_mirror_view(values);
    long double reference = 0.0L;
    for (Index i = 0; i < n; ++i) {
        host(i) = std::sin(0.37 * i) * std::pow(10.0, (i % 7) - 3);
        reference += host(i);
    }
    Kokkos::deep_copy(values, host);
    const auto sum = deterministicSum<2>(
        "test::sum", n, KOKKOS_LAMBDA(const Index i, double* s) {
            s[0] += values(i);
            s[1] += 1.0;
        });
    // Blocked summation error is about n_block * eps * sum|x|, far under 1e-10 here.
    EXPECT_NEAR(sum[0], static_cast<double>(reference), 1e-10);
    EXPECT_EQ(sum[1], static_cast<double>(n));
}

TEST(DeterministicSum, SameBitsOnRepeatAndEmptyIsZero) {
    const Index n = 50000;
    auto f = KOKKOS_LAMBDA(const Index i, double* s) {
        s[0] += 1.0 / (1.0 + i);
    };
    const auto a = deterministicSum<1>("test::a", n, f);
    const auto b = deterministicSum<1>("test::b", n, f);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(deterministicSum<1>("test::empty", 0, f)[0], 0.0);
}

} // namespace
