//! \brief The SPH pair and switch formulae of kernels/sph on the host: viscosity only between
//! approaching particles, the Balsara and Cullen-Dehnen limits, conduction from hot to cold
//! with pairwise energy balance, the time-dependent conduction clamp, the ideal gas round trip,
//! and the safeguarded Newton step of the h equation on an exact lattice sum.
#include "smoothing/KernelList.hpp"
#include "sph/ArtificialConductivity.hpp"
#include "sph/ArtificialViscosity.hpp"
#include "sph/SmoothingLength.hpp"
#include "sph/SphParams.hpp"
#include "sph/WakeUp.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace billow::kernels;

TEST(SphTerms, ViscosityActsOnlyBetweenApproachingParticles) {
    // eq. 2.13: v_sig = c_i + c_j - 3 w for w < 0, c_i + c_j otherwise.
    EXPECT_DOUBLE_EQ(signalVelocity(1.0, 2.0, -0.5, 3.0), 4.5);
    EXPECT_DOUBLE_EQ(signalVelocity(1.0, 2.0, 0.5, 3.0), 3.0);
    EXPECT_DOUBLE_EQ(viscousPi(1.0, 1.0, 4.5, 0.5, 1.0), 0.0);
    // Pi = -alpha f v_sig w / (2 rho) > 0 for approaching pairs, symmetric in i and j.
    EXPECT_DOUBLE_EQ(viscousPi(0.8, 0.5, 4.5, -0.5, 1.0 / 2.0), 0.8 * 0.5 * 4.5 * 0.5 / 4.0);
}

// Particle 0 asleep (steps of 16 ticks, signal velocity 1), particle 1 active (a new step of
// 2 ticks begins now, sound speed 10): 1 wakes 0 by both criteria of eq. 2.21.
WakeUpPass<3, Kokkos::HostSpace> wakeUpPass() {
    WakeUpPass<3, Kokkos::HostSpace> pass{};
    pass.factor = 3.0;
    pass.step_ratio = 4.0;
    pass.beta = 3.0;
    pass.support = 2.0;
    pass.ti_now = 16;
    pass.v = decltype(pass.v)("v", 2);
    pass.h = decltype(pass.h)("h", 2);
    pass.h(0) = 0.5;
    pass.h(1) = 0.7;
    pass.c = decltype(pass.c)("c", 2);
    pass.c(0) = 1.0f;
    pass.c(1) = 10.0f;
    pass.signal = decltype(pass.signal)("signal", 2);
    pass.signal(0) = 1.0f;
    pass.step_begin = decltype(pass.step_begin)("step_begin", 2);
    pass.step_end = decltype(pass.step_end)("step_end", 2);
    pass.step_begin(0) = 0;
    pass.step_end(0) = 32;
    pass.step_begin(1) = 16;
    pass.step_end(1) = 18;
    return pass;
}

// The step 0 would take after particle 1 at distance r (0: not woken).
int wakeStepAt(const WakeUpPass<3, Kokkos::HostSpace>& pass, double r) {
    WakeUpPass<3, Kokkos::HostSpace>::Accumulator a;
    pass.begin(0, a);
    PairGeometry<3> pair;
    pair.dx[0] = -r; // x_0 - x_1, with the active particle on +x
    pair.dx[1] = pair.dx[2] = 0.0;
    pair.r2 = r * r;
    pair.r = r;
    pass.interact(0, 1, pair, a);
    return a.wake_step;
}

TEST(SphTerms, WakeUpCountsNeighboursWithinEitherSupportOnly) {
    const auto pass = wakeUpPass();
    // 2 h_0 = 1, 2 h_1 = 1.4: inside the larger support 1 wakes 0 to its step of 2 ticks.
    EXPECT_EQ(wakeStepAt(pass, 0.5), 2);
    EXPECT_EQ(wakeStepAt(pass, 1.2), 2);
    // From 1.4 on (a listed pair in the list's skin) and at r = 0, nothing wakes.
    EXPECT_EQ(wakeStepAt(pass, 1.4), 0);
    EXPECT_EQ(wakeStepAt(pass, 1.5), 0);
    EXPECT_EQ(wakeStepAt(pass, 0.0), 0);
}

TEST(SphTerms, BalsaraSwitchSeparatesCompressionFromShear) {
    // eq. 2.14: pure compression -> 1, pure shear -> 0 (up to the 1e-4 c / h guard).
    EXPECT_NEAR(balsaraSwitch(-10.0, 0.0, 1.0, 0.1), 1.0, 1e-4);
    EXPECT_NEAR(balsaraSwitch(0.0, 10.0, 1.0, 0.1), 0.0, 1e-12);
    EXPECT_NEAR(balsaraSwitch(-5.0, 5.0, 1.0, 0.1), 0.5, 1e-4);
}

TEST(SphTerms, CullenDehnenRisesAtOnceAndDecaysExponentially) {
    CullenDehnenState s{0.1, -5.0, -100.0, 0.0, -1.0, 0.2, 1.0, 0.01};
    // A strong pre-shock (R = -1, converging faster and faster): alpha jumps to the target
    // alpha_loc = alpha_max H^2 A / (H^2 A + v_sig^2) of eq. 2.18, with xi = 1 (no curl).
    const double h2A = 0.2 * 0.2 * 100.0;
    EXPECT_NEAR(cullenDehnenAlpha(s, 0.025, 1.0, 4.0), h2A / (h2A + 1.0), 1e-14);
    // No compression: alpha decays towards 0 as exp(-v_sig dt / (l H)) (eq. 2.19 integrated).
    s.div_v = 1.0;
    s.div_dot = 1.0;
    s.alpha = 0.8;
    EXPECT_NEAR(cullenDehnenAlpha(s, 0.0, 1.0, 4.0), 0.8 * std::exp(-0.01 / (4.0 * 0.2)), 1e-14);
    // ... and never below alpha_min.
    s.dt = 100.0;
    EXPECT_DOUBLE_EQ(cullenDehnenAlpha(s, 0.025, 1.0, 4.0), 0.025);
    // Shear (curl >> div) keeps the switch off even when compressing (xi -> 0, eq. 2.17).
    CullenDehnenState shear{0.0, -1e-3, -100.0, 10.0, 1.0, 0.2, 1.0, 0.01};
    EXPECT_LT(cullenDehnenAlpha(shear, 0.0, 1.0, 4.0), 1e-6);
}

TEST(SphTerms, ConductionFlowsFromHotToColdAndConservesEnergy) {
    const double F_bar = -3.0; // radial kernel derivative, negative inside the support
    const double m_i = 2.0, m_j = 0.5, rho_ij = 1.5;
    const double v_c = conductionSignalVelocity(1.2, 1.0, 1.0 / rho_ij);
    EXPECT_NEAR(v_c, std::sqrt(0.2 / 1.5), 1e-15);
    const double du_i = conductionRate(m_j, 1.0 / rho_ij, 1.0, v_c, 3.0, 1.0, F_bar);
    const double du_j = conductionRate(m_i, 1.0 / rho_ij, 1.0, v_c, 1.0, 3.0, F_bar);
    EXPECT_LT(du_i, 0.0); // the hotter particle cools
    EXPECT_GT(du_j, 0.0);
    EXPECT_NEAR(m_i * du_i + m_j * du_j, 0.0, 1e-15); // eq. 2.6 is pairwise antisymmetric
}

TEST(SphTerms, TimeDependentConductivityIsClamped) {
    // eq. 2.8: alpha_c = H/2 |grad u| / u inside [alpha_min, alpha_max].
    EXPECT_DOUBLE_EQ(timeDependentConductivity(0.2, 2.0, 1.0, 0.0, 1.0), 0.2);
    EXPECT_DOUBLE_EQ(timeDependentConductivity(0.2, 200.0, 1.0, 0.0, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(timeDependentConductivity(0.2, 0.0, 1.0, 0.05, 1.0), 0.05);
}

TEST(SphTerms, IdealGasEntropyRoundTrip) {
    const IdealGas eos{5.0 / 3.0};
    const double rho = 0.37, u = 2.5;
    const double A = eos.entropyFromEnergy(rho, u);
    EXPECT_NEAR(eos.energyFromEntropy(rho, A), u, 1e-14 * u);
    // P = (gamma - 1) rho u = A rho^gamma (eq. 1.61).
    EXPECT_NEAR(eos.pressureFromEnergy(rho, u), A * std::pow(rho, 5.0 / 3.0), 1e-14);
}

// The neighbour number of a 1D lattice of unit spacing is an exact, monotonic function of h.
template <class Kernel>
void latticeSums(double h, double& n, double& dn_dh) {
    n = Kernel::W(0.0, h);
    dn_dh = Kernel::dWdh(0.0, h);
    for (int k = 1; k < 100; ++k) {
        n += 2.0 * Kernel::W(k, h);
        dn_dh += 2.0 * Kernel::dWdh(k, h);
    }
}

TEST(SphTerms, SmoothingLengthStepConvergesFromFarAndReportsANarrowSearch) {
    using Kernel = SmoothingKernel<CubicSplineDef, 1>;
    for (double h0 : {0.3, 1.0, 9.0}) {
        double h = h0;
        HBracket b{0.0, -1.0, 20.0};
        HStatus s = HStatus::Iterating;
        int iterations = 0;
        while (s == HStatus::Iterating && iterations < 60) {
            double n = 0.0, dn = 0.0;
            latticeSums<Kernel>(h, n, dn);
            s = smoothingLengthStep<1>(h, neighbourNumber<1>(h, n),
                                       neighbourNumberSlope<1>(h, n, dn), 5.0, 1e-10, b);
            ++iterations;
        }
        ASSERT_EQ(s, HStatus::Converged) << "from h0 = " << h0;
        EXPECT_LT(iterations, 40) << "from h0 = " << h0;
        double n = 0.0, dn = 0.0;
        latticeSums<Kernel>(h, n, dn);
        EXPECT_NEAR(neighbourNumber<1>(h, n), 5.0, 5e-10);
    }
    // A root beyond the list's reach is reported, not guessed.
    double h = 0.5;
    HBracket b{0.0, -1.0, 0.5};
    double n = 0.0, dn = 0.0;
    latticeSums<Kernel>(h, n, dn);
    EXPECT_EQ(smoothingLengthStep<1>(h, neighbourNumber<1>(h, n), neighbourNumberSlope<1>(h, n, dn),
                                     5.0, 1e-10, b),
              HStatus::NeedsWiderSearch);
}

} // namespace
