//! \brief Unit tests of the MFM per-pair and per-particle formulae: the HLLC contact state
//! against the exact Riemann solver (Toro 2009), positivity at vacuum, the slope limiters'
//! bounds (thesis eq. 2.22-2.26), GIZMO's pairwise limiter (Hopkins 2015 eq. B2-B3), the
//! gradient matrix and its ill-conditioned fallback (eq. 1.80-1.81), and the face area's
//! antisymmetry (eq. 1.86).
#include "mfm/EffectiveFace.hpp"
#include "mfm/Flux.hpp"
#include "mfm/Gradients.hpp"
#include "mfm/Reconstruct.hpp"
#include "mfm/SlopeLimiters.hpp"
#include "riemann/Solvers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace billow::kernels;
using riemann::Primitive1d;

// Toro's tests 1-5 (Toro 2009, table 4.1) for gamma = 1.4.
const Primitive1d kToro[5][2] = {{{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}},
                                 {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},
                                 {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}},
                                 {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}},
                                 {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}}};

// HLLC is exact for isolated contacts and, as a consistent approximate solver, agrees with the
// exact star state to second order in the jump: across the small jumps that reconstruction
// leaves at most faces, the two solvers give the same fluxes. (Across Toro's large jumps
// HLLC's S* and p* differ by up to 35%: Sod's S* is 0.61 against u* = 0.93.)
TEST(MfmTerms, HllcAgreesWithTheExactSolverToSecondOrderInTheJump) {
    for (const auto& test : kToro) {
        double previous = -1.0;
        for (const double eps : {1e-2, 1e-3}) {
            // L and R pulled towards their mean: jumps of relative size ~eps.
            auto blend = [&](const Primitive1d& a, const Primitive1d& b) {
                return Primitive1d{0.5 * (a.rho + b.rho) + 0.5 * eps * (a.rho - b.rho),
                                   0.5 * (a.u + b.u) + 0.5 * eps * (a.u - b.u),
                                   0.5 * (a.p + b.p) + 0.5 * eps * (a.p - b.p)};
            };
            const auto L = blend(test[0], test[1]), R = blend(test[1], test[0]);
            const auto exact = riemann::ExactSolver::contact(L, R, 1.4);
            const auto hllc = riemann::HllcSolver::contact(L, R, 1.4);
            const double c = std::sqrt(1.4 * 0.5 * (L.p + R.p) / (0.5 * (L.rho + R.rho)));
            const double error =
                std::abs(hllc.p - exact.p) / exact.p + std::abs(hllc.u - exact.u) / c;
            // The jump itself is O(eps); a consistent solver errs by O(eps^2) at most.
            EXPECT_LT(error, 10.0 * eps * eps) << "eps " << eps;
            // A tenth of the jump: a hundredth of the error, within a factor 3.
            if (previous > 0.0) {
                EXPECT_LT(error, previous / 30.0);
            }
            previous = error;
        }
    }
}

TEST(MfmTerms, RiemannSolversAreExactForContactsAndUniformStates) {
    // An isolated contact (equal p and u) and a uniform state move without waves.
    const Primitive1d L{1.0, 0.3, 2.0}, R{0.2, 0.3, 2.0};
    for (const auto& s : {riemann::HllcSolver::contact(L, R, 5.0 / 3.0),
                          riemann::ExactSolver::contact(L, R, 5.0 / 3.0),
                          riemann::HllcSolver::contact(L, L, 5.0 / 3.0)}) {
        EXPECT_NEAR(s.p, 2.0, 1e-12);
        EXPECT_NEAR(s.u, 0.3, 1e-12);
    }
}

TEST(MfmTerms, VacuumGivesNoFluxAndNoNaN) {
    // Receding states beyond the vacuum condition (Toro eq. 4.40), and a vacuum side.
    const Primitive1d L{1.0, -20.0, 0.4}, R{1.0, 20.0, 0.4}, empty{0.0, 0.0, 0.0};
    for (const auto& s :
         {riemann::HllcSolver::contact(L, R, 1.4), riemann::ExactSolver::contact(L, R, 1.4),
          riemann::HllcSolver::contact(L, empty, 1.4)}) {
        EXPECT_TRUE(s.vacuum);
        EXPECT_EQ(s.p, 0.0);
        EXPECT_EQ(s.u, 0.0);
    }
    // Just short of vacuum HLLC's p* may come out negative: it is clipped, never NaN.
    const auto near = riemann::HllcSolver::contact({1.0, -3.5, 0.4}, {1.0, 3.5, 0.4}, 1.4);
    EXPECT_FALSE(near.vacuum);
    EXPECT_GE(near.p, 0.0);
    EXPECT_TRUE(std::isfinite(near.u));
}

TEST(MfmTerms, SpringelLimiterKeepsFaceValuesInsideTheNeighbourRange) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 1000; ++trial) {
        const double phi_i = unit(rng);
        double phi_min = phi_i, phi_max = phi_i, d_min = 0.0, d_max = 0.0;
        double phi_j[12], delta[12];
        for (int j = 0; j < 12; ++j) {
            phi_j[j] = unit(rng);
            delta[j] = 2.0 * unit(rng); // unlimited extrapolations, often beyond the range
            phi_min = std::min(phi_min, phi_j[j]);
            phi_max = std::max(phi_max, phi_j[j]);
            d_min = std::min(d_min, delta[j]);
            d_max = std::max(d_max, delta[j]);
        }
        for (const double beta : {1.0, 1.5, 2.0}) {
            const double alpha = cellLimiter(phi_i, phi_min, phi_max, d_min, d_max, beta);
            EXPECT_GE(alpha, 0.0);
            EXPECT_LE(alpha, 1.0);
            // Eq. 2.25: each face value may leave [phi_min, phi_max] by at most (beta - 1)
            // times i's distance to that bound (beta = 1, Springel's eq. 2.24: not at all).
            const double hi = phi_max + (beta - 1.0) * (phi_max - phi_i);
            const double lo = phi_min - (beta - 1.0) * (phi_i - phi_min);
            for (int j = 0; j < 12; ++j) {
                const double face = phi_i + alpha * delta[j];
                EXPECT_LE(face, hi + 1e-14) << "beta " << beta;
                EXPECT_GE(face, lo - 1e-14) << "beta " << beta;
            }
        }
    }
}

TEST(MfmTerms, GizmoBetaFollowsTheConditionNumber) {
    // Eq. 2.26 with beta_min = 1, beta_max = 2, N_crit = 100.
    EXPECT_EQ(gizmoBeta(1.0, 1.0, 2.0, 100.0), 2.0);
    EXPECT_EQ(gizmoBeta(100.0, 1.0, 2.0, 100.0), 2.0);
    EXPECT_DOUBLE_EQ(gizmoBeta(160.0, 1.0, 2.0, 100.0), 1.25);
    EXPECT_EQ(gizmoBeta(1e4, 1.0, 2.0, 100.0), 1.0);
}

TEST(MfmTerms, PairwiseLimiterStaysNearThePairAndKeepsSign) {
    // Rising pair: a face value far above is pulled to the interpolant plus psi2 |dphi|.
    EXPECT_DOUBLE_EQ(pairwiseLimit(5.0, 1.0, 2.0, 0.5, 0.5, 0.25), 1.5 + 0.25);
    // Far below: raised to the pair minimum less psi1 |dphi|.
    EXPECT_DOUBLE_EQ(pairwiseLimit(-3.0, 1.0, 2.0, 0.5, 0.5, 0.25), 0.5);
    // Falling pair, mirror image.
    EXPECT_DOUBLE_EQ(pairwiseLimit(-5.0, 2.0, 1.0, 0.5, 0.5, 0.25), 1.5 - 0.25);
    // Equal values: first order.
    EXPECT_EQ(pairwiseLimit(7.0, 1.0, 1.0, 0.5, 0.5, 0.25), 1.0);
    // Below a positive pair that rises towards j, the value stays positive: the lower bound
    // shrinks towards zero instead of crossing it (eq. B3). (Towards a falling j the bound is
    // the interpolant less psi2 |dphi|, which can be negative: the flux pass then falls back
    // to first order for rho and P.)
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 1000; ++trial) {
        const double a = 1e-3 + unit(rng), b = a + 10.0 * unit(rng);
        EXPECT_GT(pairwiseLimit(-10.0, a, b, unit(rng), 0.5, 0.25), 0.0);
        // Either way the value ends within psi1 |dphi| of the pair's range.
        const double face = pairwiseLimit(20.0 * (unit(rng) - 0.5), b, a, unit(rng), 0.5, 0.25);
        EXPECT_LE(face, b + 0.5 * (b - a) + 1e-14);
        EXPECT_GE(face, a - 0.5 * (b - a) - 1e-14);
    }
}

TEST(MfmTerms, GradientMatrixInvertsAndFallsBackWhenIllConditioned) {
    SmallMatrix<3> E = SmallMatrix<3>::zero();
    E.a[0][0] = 2.0;
    E.a[1][1] = 2.0;
    E.a[2][2] = 2.0;
    auto g = gradientMatrix(E, 1000.0);
    EXPECT_FALSE(g.fallback);
    EXPECT_DOUBLE_EQ(g.condition, 1.0); // isotropic
    EXPECT_DOUBLE_EQ(g.B.a[1][1], 0.5);
    // A general SPD matrix: B E = I.
    const double M[3][3] = {{4.0, 1.0, 0.5}, {1.0, 3.0, 0.2}, {0.5, 0.2, 2.0}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            E.a[r][c] = M[r][c];
    g = gradientMatrix(E, 1000.0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            double s = 0.0;
            for (int k = 0; k < 3; ++k)
                s += g.B.a[r][k] * M[k][c];
            EXPECT_NEAR(s, r == c ? 1.0 : 0.0, 1e-14);
        }
    // Neighbours all on one line: E is singular; B falls back to the isotropic inverse.
    E = SmallMatrix<3>::zero();
    E.a[0][0] = 3.0;
    g = gradientMatrix(E, 1000.0);
    EXPECT_TRUE(g.fallback);
    EXPECT_DOUBLE_EQ(g.B.a[0][0], 1.0);
    EXPECT_DOUBLE_EQ(g.B.a[2][2], 1.0);
    EXPECT_EQ(g.B.a[0][1], 0.0);
    EXPECT_TRUE(std::isfinite(g.condition));
    // Nearly flat: finite but above the danger threshold.
    E.a[1][1] = 3.0;
    E.a[2][2] = 1e-6;
    g = gradientMatrix(E, 1000.0);
    EXPECT_TRUE(g.fallback);
    EXPECT_GT(g.condition, 1000.0);
}

TEST(MfmTerms, FaceAreaIsAntisymmetric) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.1, 1.0);
    SmallMatrix<3> B_i, B_j;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            B_i.a[r][c] = unit(rng);
            B_j.a[r][c] = unit(rng);
        }
    const double dx[3] = {0.3, -0.1, 0.2}, dx_back[3] = {-0.3, 0.1, -0.2};
    double A_ij[3], A_ji[3];
    faceArea(B_i.a, 0.7, 1.0 / 3.0, B_j.a, 0.4, 0.5, dx, A_ij);
    faceArea(B_j.a, 0.4, 0.5, B_i.a, 0.7, 1.0 / 3.0, dx_back, A_ji);
    for (int d = 0; d < 3; ++d)
        EXPECT_EQ(A_ij[d], -A_ji[d]); // bitwise: the flux pass relies on it
}

// Exactly one particle of each pair owns it at an evaluation (the reaction pass relies on it):
// the only one evaluated, else the shorter step, else the lower ID.
TEST(MfmTerms, EachPairHasExactlyOneOwner) {
    for (const bool i_eval : {false, true})
        for (const bool j_eval : {false, true}) {
            if (!i_eval && !j_eval)
                continue; // nobody computes the pair then
            for (const int step_i : {1, 2, 4})
                for (const int step_j : {1, 2, 4})
                    for (const std::int64_t id_i : {3, 7}) {
                        const std::int64_t id_j = 10 - id_i;
                        const bool i_owns = i_eval && ownsPair(step_i, j_eval, step_j, id_i, id_j);
                        const bool j_owns = j_eval && ownsPair(step_j, i_eval, step_i, id_j, id_i);
                        EXPECT_NE(i_owns, j_owns) << i_eval << j_eval << step_i << step_j;
                        if (i_eval && j_eval && step_i != step_j) {
                            EXPECT_EQ(i_owns, step_i < step_j);
                        }
                    }
        }
}

} // namespace
