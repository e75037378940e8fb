//! \brief The deterministic sum: correct, and the same bits on repeat.
#include "core/Reduce.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace billow;

// Device lambdas may not live in a TEST body (a private member function under nvcc).
std::array<double, 2> sumAndCount(const ScalarView<>& values) {
    return deterministicSum<2>(
        "test::sum", static_cast<Index>(values.extent(0)), KOKKOS_LAMBDA(const Index i, double* s) {
            s[0] += values(i);
            s[1] += 1.0;
        });
}

double harmonic(Index n) {
    return deterministicSum<1>(
        "test::harmonic", n,
        KOKKOS_LAMBDA(const Index i, double* s) { s[0] += 1.0 / (1.0 + i); })[0];
}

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
    const auto sum = sumAndCount(values);
    // Blocked summation error is about n_block * eps * sum|x| ~ 1e-11 here, under the 1e-10 bar.
    EXPECT_NEAR(sum[0], static_cast<double>(reference), 1e-10);
    EXPECT_EQ(sum[1], static_cast<double>(n));
}

TEST(DeterministicSum, SameBitsOnRepeatAndEmptyIsZero) {
    EXPECT_EQ(harmonic(50000), harmonic(50000));
    EXPECT_EQ(harmonic(0), 0.0);
    // Sum of 1/k for k = 1..50000 is ln(50000) + gamma + 1/(2n) - ...; rounding stays < 1e-12.
    EXPECT_NEAR(harmonic(50000), std::log(50000.0) + 0.5772156649015329 + 1.0 / 100000.0, 1e-9);
}

} // namespace
