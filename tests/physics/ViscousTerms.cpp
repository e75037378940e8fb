//! \brief The physical-viscosity terms of one force evaluation, run through the driver on 2D
//! periodic lattices: in SPH (thesis eq. 4.21-4.25, heating eq. 4.32) and as MFM face fluxes,
//! the viscous acceleration of a shear wave v_x = A sin(k y) is nu d^2 v_x / dy^2 = -nu k^2 v_x
//! (to the kernel's smoothing error, (k H)^2 ~ 0.3 here), and with a random velocity field the
//! pair terms conserve momentum and energy to round-off.
#include "app/RunOptions.hpp"
#include "hydro/mfm/MfmScheme.hpp"
#include "hydro/sph/SphScheme.hpp"
#include "io/HostTransfer.hpp"
#include "smoothing/KernelList.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace billow;
using Wc6 = kernels::SmoothingKernel<kernels::WendlandC6Def, 2>;
using Cubic = kernels::SmoothingKernel<kernels::CubicSplineDef, 2>;
using ViscousSph = SphScheme<Wc6, false, true>;
using ViscousMfm = MfmScheme<Cubic, kernels::riemann::HllcSolver, true>;

constexpr double kEta = 0.01, kRho = 1.0, kP = 1.0, kAmplitude = 0.01;

// A cells^2 lattice in the periodic unit square with rho = 1, P = 1 (gamma 5/3), jittered by
// `jitter` spacings; velocities v_x = A sin(2 pi y) plus `random` times a seeded random field.
ParticleData shearLattice(int cells, double jitter, double random) {
    ParticleData ics;
    ics.dimension = 2;
    ics.box = {1.0, 1.0};
    const double a = 1.0 / cells;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = 0; k < cells * cells; ++k) {
        const double x = (k % cells + 0.5 + jitter * unit(rng)) * a;
        const double y = (k / cells + 0.5 + jitter * unit(rng)) * a;
        ics.coordinates.insert(ics.coordinates.end(), {x, y, 0.0});
        ics.velocities.insert(
            ics.velocities.end(),
            {kAmplitude * std::sin(2.0 * M_PI * y) + random * unit(rng), random * unit(rng), 0.0});
        ics.masses.push_back(kRho * a * a);
        ics.internal_energy.push_back(kP / (2.0 / 3.0 * kRho));
        ics.ids.push_back(k + 1);
    }
    return ics;
}

RunOptions viscousConfig(double neighbours, double eta) {
    RunOptions c;
    c.scene.dimension = 2;
    c.scene.gamma = 5.0 / 3.0;
    c.hydro.neighbours = neighbours;
    c.hydro.formulation = kernels::Formulation::Energy; // du/dt holds the whole energy exchange
    c.viscosity.mode = kernels::ViscositySwitch::Constant;
    c.viscosity.alpha = 0.0;
    c.conductivity.mode = kernels::ConductivityMode::Off;
    c.physical_viscosity.mode = kernels::PhysicalViscosityMode::Constant;
    c.physical_viscosity.shear_viscosity = eta;
    return c;
}

//! Accelerations and thermal rates of one global-step force evaluation of every particle.
struct Rates {
    std::vector<double> x, v, m, a, rate; // x, v, a as N x 2
};

template <class Scheme>
Rates evaluate(const ParticleData& ics, const RunOptions& config) {
    constexpr int Dim = 2;
    Scheme scheme(std::get<typename Scheme::Params>(schemeParamsOf(config)));
    Box<Dim> box;
    box.length[0] = box.length[1] = 1.0;
    box.periodic = true;
    const double h0 = Scheme::KernelType::hForNeighbours(config.hydro.neighbours, ics.size());
    HydroDriver<Dim> driver(
        box, io::particlesFromHost<Dim>(ics, scheme.fields(), scheme.ghostFields(), h0), 0.1,
        Scheme::criterion);
    driver.rebuildNeighbors();
    scheme.initialise(driver);
    auto& p = driver.particles();
    const Index n = p.nLocal();
    TimeLine line;
    line.length = 1.0;
    Kokkos::deep_copy(p.integer(Field::StepBegin), 0);
    Kokkos::deep_copy(p.integer(Field::StepEnd), 0);
    scheme.force(driver, allIndices("test::all", n), line);
    const auto host = [](const auto& view) {
        return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    };
    const auto x = host(p.x), v = host(p.v), a = host(p.vector(Field::Acceleration));
    const auto m = host(p.m), rate = host(p.scalar(Field::ThermalRate));
    Rates r;
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            r.x.push_back(x(i, d));
            r.v.push_back(v(i, d));
            r.a.push_back(a(i, d));
        }
        r.m.push_back(m(i));
        r.rate.push_back(rate(i));
    }
    return r;
}

//! How the viscous acceleration of the shear wave compares with -nu k^2 v_x.
struct ShearWaveCheck {
    double projected; //!< |<a_visc sin k y> / <-nu k^2 v_x sin k y> - 1|: the mode's decay rate
    double worst;     //!< worst |a_visc / (-nu k^2 v_x) - 1| where |sin k y| > 1/2
};

// The viscous acceleration is the difference of the viscous and inviscid evaluations (the
// inviscid one carries the lattice's tiny pressure residual).
template <class Scheme>
ShearWaveCheck shearWave(double neighbours) {
    const auto ics = shearLattice(48, 0.0, 0.0);
    const auto viscous = evaluate<Scheme>(ics, viscousConfig(neighbours, kEta));
    const auto inviscid = evaluate<Scheme>(ics, viscousConfig(neighbours, 0.0));
    const double k = 2.0 * M_PI, nu = kEta / kRho;
    ShearWaveCheck check{0.0, 0.0};
    double projected = 0.0, expected_projected = 0.0;
    for (std::size_t i = 0; i < viscous.m.size(); ++i) {
        const double s = std::sin(k * viscous.x[2 * i + 1]);
        const double a_visc = viscous.a[2 * i] - inviscid.a[2 * i];
        const double expected = -nu * k * k * kAmplitude * s;
        projected += a_visc * s;
        expected_projected += expected * s;
        if (std::abs(s) > 0.5)
            check.worst = std::max(check.worst, std::abs(a_visc / expected - 1.0));
    }
    check.projected = std::abs(projected / expected_projected - 1.0);
    return check;
}

TEST(ViscousTerms, SphShearWaveAccelerationIsNuLaplacian) {
    // Wendland C6 at 60 neighbours, H = 0.09: the smoothing error is ~(k H)^2 / 10 ~ 3%.
    const auto check = shearWave<ViscousSph>(60.0);
    std::printf("SPH shear wave: mode %.4f, worst particle %.4f\n", check.projected, check.worst);
    EXPECT_LT(check.projected, 0.05);
    EXPECT_LT(check.worst, 0.05);
}

// MFM's fluxes use the slope-limited gradients (as GIZMO's): near the extrema of v_x the
// limiter redistributes the stress between neighbouring rows (up to 50% per particle there),
// but the mode's decay rate, which the projection measures, stays within the smoothing error.
TEST(ViscousTerms, MfmShearWaveAccelerationIsNuLaplacian) {
    const auto check = shearWave<ViscousMfm>(20.0);
    std::printf("MFM shear wave: mode %.4f, worst particle %.4f\n", check.projected, check.worst);
    EXPECT_LT(check.projected, 0.05);
}

//! sum m a and the energy exchange sum m (v . a + du/dt) (SPH's energy formulation) or sum m
//! de/dt (MFM) of one evaluation, each with the scale of its terms, and how much the viscous
//! terms moved the accelerations.
struct Balance {
    double p[2] = {0.0, 0.0}, p_scale = 0.0, E = 0.0, E_scale = 0.0, viscous = 0.0;
};

template <class Scheme>
Balance balance(double neighbours, bool work_in_rate) {
    const auto ics = shearLattice(24, 0.3, 0.05);
    const auto r = evaluate<Scheme>(ics, viscousConfig(neighbours, 0.05));
    const auto inviscid = evaluate<Scheme>(ics, viscousConfig(neighbours, 0.0));
    Balance b;
    for (std::size_t i = 0; i < r.m.size(); ++i) {
        double work = 0.0;
        for (int d = 0; d < 2; ++d) {
            b.p[d] += r.m[i] * r.a[2 * i + d];
            b.p_scale += std::abs(r.m[i] * r.a[2 * i + d]);
            work += r.v[2 * i + d] * r.a[2 * i + d];
            b.viscous += std::abs(r.a[2 * i + d] - inviscid.a[2 * i + d]);
        }
        if (work_in_rate)
            work = 0.0;
        b.E += r.m[i] * (work + r.rate[i]);
        b.E_scale += r.m[i] * (std::abs(work) + std::abs(r.rate[i]));
    }
    return b;
}

void expectConserved(const Balance& b) {
    EXPECT_GT(b.viscous, 1e-3 * b.p_scale); // the viscous terms act
    EXPECT_LT(std::abs(b.p[0]), 1e-13 * b.p_scale);
    EXPECT_LT(std::abs(b.p[1]), 1e-13 * b.p_scale);
    EXPECT_LT(std::abs(b.E), 1e-13 * b.E_scale);
}

// With global steps every pair term is exactly antisymmetric and the SPH heating of eq. 4.32
// is the work of the viscous pair forces (the gradient of eq. 4.22 in both), so
// sum m a = 0 and sum m (v . a + du/dt) = 0 to round-off.
TEST(ViscousTerms, SphConservesMomentumAndEnergy) {
    expectConserved(balance<ViscousSph>(60.0, false));
}

// MFM's viscous face fluxes are the face's: sum m a = 0 and sum m de/dt = 0 to round-off
// (every particle evaluated, so each pair's flux lands on both sides).
TEST(ViscousTerms, MfmFacesConserveMomentumAndEnergy) {
    expectConserved(balance<ViscousMfm>(20.0, true));
}

} // namespace
