//! \brief The MFM passes on a jittered lattice in an open box, run through the driver: the
//! least-squares gradients (thesis eq. 1.78-1.81) must reproduce linear fields of P and v
//! exactly (rho = m omega stays the kernel estimate, which the volumes need; its gradient
//! shares the code path of P's) at every particle whose E_i is well conditioned (boundary particles
//! included, since least squares needs no symmetric neighbourhood); the limiters must leave those
//! gradients alone; and the flux pass' rates must sum to zero (pairwise antisymmetric fluxes).
#include "hydro/mfm/MfmScheme.hpp"
#include "io/HostTransfer.hpp"
#include "smoothing/KernelList.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace billow;

template <int Dim>
ParticleData jitteredLattice(int cells, double jitter, unsigned seed) {
    ParticleData ics;
    ics.dimension = Dim;
    ics.box.assign(Dim, 1.0);
    const double a = 1.0 / cells;
    std::size_t n = 1;
    for (int d = 0; d < Dim; ++d)
        n *= cells;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-jitter, jitter);
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t rest = k;
        for (int d = 0; d < 3; ++d) {
            ics.coordinates.push_back(d < Dim ? (rest % cells + 0.5 + offset(rng)) * a : 0.0);
            ics.velocities.push_back(0.0);
            rest /= cells;
        }
        ics.masses.push_back(std::pow(a, Dim));
        ics.internal_energy.push_back(1.0);
        ics.ids.push_back(static_cast<std::int64_t>(k + 1));
    }
    return ics;
}

template <class Kernel>
void checkLinearFields(int cells, double n_ngb, const std::string& limiter) {
    constexpr int Dim = Kernel::dim;
    const auto ics = jitteredLattice<Dim>(cells, 0.3, 17);
    kernels::MfmParams params;
    params.eos.gamma = 5.0 / 3.0;
    params.neighbours = n_ngb;
    params.mfm.limiter =
        limiter == "gizmo" ? kernels::SlopeLimiter::Gizmo : kernels::SlopeLimiter::Springel;
    using Scheme = MfmScheme<Kernel, kernels::riemann::HllcSolver>;
    Scheme scheme(params);
    Box<Dim> box;
    box.periodic = false;
    for (int d = 0; d < Dim; ++d)
        box.length[d] = 1.0;
    const double h0 = Kernel::hForNeighbours(n_ngb, std::pow(cells, Dim));
    HydroDriver<Dim> driver(
        box, io::particlesFromHost<Dim>(ics, scheme.fields(), scheme.ghostFields(), h0), 0.1,
        Scheme::criterion);
    driver.rebuildNeighbors();
    scheme.initialise(driver);

    // Replace P and v by linear fields (P positive everywhere in the unit box).
    auto& p = driver.particles();
    const Index n = p.nLocal();
    const double g_P[3] = {-0.4, 0.25, 0.15};
    const double G[3][3] = {{0.5, -0.3, 0.2}, {0.1, 0.7, -0.6}, {-0.2, 0.4, 0.3}};
    {
        auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
        auto rho =
            Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.single(Field::Density));
        auto P = Kokkos::create_mirror_view(p.single(Field::Pressure));
        auto c = Kokkos::create_mirror_view(p.single(Field::SoundSpeed));
        auto v = Kokkos::create_mirror_view(p.v);
        for (Index i = 0; i < n; ++i) {
            double P_i = 3.0; // in double, then stored (rounded once) in float
            for (int b = 0; b < Dim; ++b)
                P_i += g_P[b] * x(i, b);
            P(i) = static_cast<float>(P_i);
            c(i) = std::sqrt(5.0 / 3.0 * P(i) / rho(i));
            for (int a = 0; a < Dim; ++a) {
                v(i, a) = 0.1 * a;
                for (int b = 0; b < Dim; ++b)
                    v(i, a) += G[a][b] * x(i, b);
            }
        }
        Kokkos::deep_copy(p.single(Field::Pressure), P);
        Kokkos::deep_copy(p.single(Field::SoundSpeed), c);
        Kokkos::deep_copy(p.v, v);
    }
    // Every particle evaluated now with a step of 4 ticks of a unit segment: the flux pass
    // integrates the pairs each owns, the reaction pass gives the partners their side.
    const auto all = allIndices("test::all", n);
    TimeLine line;
    line.length = 1.0;
    Kokkos::deep_copy(p.integer(Field::StepBegin), 0);
    Kokkos::deep_copy(p.integer(Field::StepEnd), 0);
    scheme.force(driver, all, line);
    Kokkos::deep_copy(p.integer(Field::StepEnd), 4);
    scheme.reactions(driver, line, 0, false, true);
    const double w = 0.5 * 4 * line.tick(); // the owners' opening half step

    const auto host = [](const auto& view) {
        return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    };
    const auto grad_P = host(p.singleVector(Field::PressureGradient));
    const auto grad_v = host(p.singleTensor(Field::VelocityGradient));
    const auto condition = host(p.single(Field::ConditionNumber));
    const auto a = host(p.vector(Field::Acceleration));
    const auto e_dot = host(p.scalar(Field::ThermalRate));
    const auto m = host(p.m);
    const auto impulse = host(p.vector(Field::OpeningImpulse));
    const auto impulse_E = host(p.scalar(Field::OpeningEnergy));
    int checked = 0;
    double momentum[3] = {0.0, 0.0, 0.0}, momentum_scale = 0.0, energy = 0.0, energy_scale = 0.0;
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            momentum[d] += m(i) * a(i, d) * w + impulse(i, d);
            momentum_scale += std::abs(m(i) * a(i, d) * w);
        }
        energy += m(i) * e_dot(i) * w + impulse_E(i);
        energy_scale += std::abs(m(i) * e_dot(i) * w);
        if (!(condition(i) <= params.mfm.condition_danger))
            continue;
        ++checked;
        // Exact up to round-off, amplified by E_i's condition number. B_i, the gradients and P
        // are stored in float (FieldKind::Single), 2^-24 relative each: B_i's and the output's
        // on gradients of order 1, and P's (|P| < 4) through differences over ~1/cells.
        const double eps = std::numeric_limits<float>::epsilon();
        const double tol = condition(i) * eps * (4.0 + 4.0 * 4.0 * cells);
        for (int b = 0; b < Dim; ++b) {
            EXPECT_NEAR(grad_P(i, b), g_P[b], tol) << "particle " << i;
            for (int c = 0; c < Dim; ++c)
                EXPECT_NEAR(grad_v(i, c, b), G[c][b], tol) << "particle " << i;
        }
    }
    // Nearly all particles have well-conditioned E: only sparse corners may fall back.
    EXPECT_GT(checked, 0.9 * n);
    for (int d = 0; d < Dim; ++d)
        EXPECT_LT(std::abs(momentum[d]), 1e-13 * momentum_scale) << "axis " << d;
    EXPECT_LT(std::abs(energy), 1e-13 * energy_scale);
}

TEST(MfmGradients, LinearFieldsAreExactIn2dSpringel) {
    checkLinearFields<kernels::SmoothingKernel<kernels::CubicSplineDef, 2>>(16, 20.0, "springel");
}

TEST(MfmGradients, LinearFieldsAreExactIn3dGizmo) {
    checkLinearFields<kernels::SmoothingKernel<kernels::WendlandC6Def, 3>>(8, 100.0, "gizmo");
}

TEST(MfmGradients, LinearFieldsAreExactIn1d) {
    checkLinearFields<kernels::SmoothingKernel<kernels::CubicSplineDef, 1>>(64, 4.0, "springel");
}

} // namespace
