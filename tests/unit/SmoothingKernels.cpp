//! \brief Property tests of every smoothing kernel in 1, 2 and 3 dimensions.
#include "smoothing/KernelList.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

namespace {

using namespace billow::kernels;
constexpr double pi = 3.14159265358979323846;

template <class Def, int D>
struct Case {
    using Kernel = SmoothingKernel<Def, D>;
};

template <class T>
class SmoothingKernelTest : public ::testing::Test {};

// Every kernel of the kernel list (AllKernelDefs) in 1, 2 and 3 dimensions: a kernel added to
// the list is tested here without another edit.
template <class... Defs>
auto casesOf(KernelDefList<Defs...>)
    -> decltype(std::tuple_cat(std::tuple<Case<Defs, 1>, Case<Defs, 2>, Case<Defs, 3>>()...));
template <class Tuple>
struct TypesOf;
template <class... Cases>
struct TypesOf<std::tuple<Cases...>> {
    using type = ::testing::Types<Cases...>;
};
using AllCases = TypesOf<decltype(casesOf(AllKernelDefs{}))>::type;
TYPED_TEST_SUITE(SmoothingKernelTest, AllCases);

// Surface measure of the sphere of radius r in D dimensions: the radial integration weight.
template <int D>
double shell(double r) {
    return D == 1 ? 2.0 : (D == 2 ? 2.0 * pi * r : 4.0 * pi * r * r);
}

TYPED_TEST(SmoothingKernelTest, IntegratesToOne) {
    using K = typename TypeParam::Kernel;
    constexpr int D = K::dim;
    const double h = 0.7;
    // Composite Simpson on [0, 2h]; 20000 intervals put the quadrature error near 1e-10 even
    // at the cubic spline's kink (second-derivative jump at q = 1), far below the 1e-6 bar.
    const int n = 20000;
    const double H = 2.0 * h, dr = H / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double r = k * dr;
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        sum += w * shell<D>(r) * K::W(r, h);
    }
    EXPECT_NEAR(sum * dr / 3.0, 1.0, 1e-6);
}

TYPED_TEST(SmoothingKernelTest, CompactSupport) {
    using K = typename TypeParam::Kernel;
    const double h = 1.3;
    for (double q : {2.0, 2.0 + 1e-12, 2.5, 10.0}) {
        EXPECT_EQ(K::W(q * h, h), 0.0) << "q = " << q;
        EXPECT_EQ(K::dWdr(q * h, h), 0.0) << "q = " << q;
        EXPECT_EQ(K::dWdh(q * h, h), 0.0) << "q = " << q;
    }
    // Continuity at the edge: W and dW/dr vanish as q -> 2 from inside.
    EXPECT_NEAR(K::W((2.0 - 1e-7) * h, h), 0.0, 1e-12);
    EXPECT_NEAR(K::dWdr((2.0 - 1e-7) * h, h), 0.0, 1e-8);
}

TYPED_TEST(SmoothingKernelTest, NonNegativeAndMonotone) {
    using K = typename TypeParam::Kernel;
    const double h = 0.9;
    double previous = K::W(0.0, h);
    EXPECT_GT(previous, 0.0);
    for (int k = 1; k <= 4000; ++k) {
        const double r = 2.0 * h * k / 4000.0;
        const double w = K::W(r, h);
        EXPECT_GE(w, 0.0) << "r = " << r;
        EXPECT_LE(w, previous) << "r = " << r;
        EXPECT_LE(K::dWdr(r, h), 0.0) << "r = " << r;
        previous = w;
    }
}

TYPED_TEST(SmoothingKernelTest, DerivativesMatchFiniteDifferences) {
    using K = typename TypeParam::Kernel;
    const double h = 1.1;
    const double scale = std::abs(K::dWdr(0.5 * h, h)) + std::abs(K::W(0.0, h));
    for (int k = 1; k < 200; ++k) {
        const double r = 2.0 * h * k / 200.0;
        const double e = 1e-6 * h;
        // Central differences: truncation ~e^2 W''' / 6 ~ 1e-12, round-off ~1e-16 W / e ~ 1e-10.
        const double dr = (K::W(r + e, h) - K::W(r - e, h)) / (2.0 * e);
        const double dh = (K::W(r, h + e) - K::W(r, h - e)) / (2.0 * e);
        EXPECT_NEAR(K::dWdr(r, h), dr, 1e-6 * scale) << "r = " << r;
        EXPECT_NEAR(K::dWdh(r, h), dh, 1e-6 * scale) << "r = " << r;
    }
}

TYPED_TEST(SmoothingKernelTest, NeighbourNumberConvention) {
    using K = typename TypeParam::Kernel;
    constexpr int D = K::dim;
    const double n = 3.7, N = 57.0;
    const double h = K::hForNeighbours(N, n);
    // N_ngb = V_d (2h)^d n (docs/kernels.md).
    EXPECT_NEAR(unitBallVolume<D>() * std::pow(2.0 * h, D) * n, N, 1e-12 * N);
}

// The thesis' own forms with support 2h: eq. 1.45-1.46 (cubic, C_norm = 1/pi in 3D) and
// eq. 2.10 (Wendland C6, C_norm = 1365/(512 pi)); billow's u = r/(2h) forms must equal them.
TEST(SmoothingKernel, CubicSplineMatchesThesisEq146) {
    using K = SmoothingKernel<CubicSplineDef, 3>;
    const double h = 0.8;
    for (int k = 0; k < 100; ++k) {
        const double q = 2.0 * k / 100.0;
        const double f = q < 1.0 ? 0.25 * std::pow(2.0 - q, 3) - std::pow(1.0 - q, 3)
                                 : 0.25 * std::pow(2.0 - q, 3);
        EXPECT_NEAR(K::W(q * h, h), f / (pi * h * h * h), 1e-13) << "q = " << q;
    }
}

TEST(SmoothingKernel, WendlandC6MatchesThesisEq210) {
    using K = SmoothingKernel<WendlandC6Def, 3>;
    const double h = 1.2;
    for (int k = 0; k < 100; ++k) {
        const double q = 2.0 * k / 100.0;
        const double f =
            std::pow(1.0 - q / 2.0, 8) * (4.0 * q * q * q + 25.0 * q * q / 4.0 + 4.0 * q + 1.0);
        EXPECT_NEAR(K::W(q * h, h), 1365.0 / (512.0 * pi) * f / (h * h * h), 1e-13) << "q = " << q;
    }
}

} // namespace
