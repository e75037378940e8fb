//! \brief A uniform periodic lattice in uniform motion: the SPH density of every particle must
//! equal the exact lattice sum rho = m sum_k W(a |k|, h) (thesis eq. 1.41) at the smoothing
//! length the h iteration chose, that h must give the target neighbour number, and both must
//! stay so at all times, since a uniform translation changes no distance. Exercises drift,
//! wrap, halo, cell sort, neighbour list, the h solver and the density pass together.
#include "analysis/Totals.hpp"
#include "hydro/sph/SphScheme.hpp"
#include "integrate/Drift.hpp"
#include "io/HostTransfer.hpp"
#include "smoothing/KernelList.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace billow;

template <class Kernel>
double exactLatticeDensity(double a, double m, double h) {
    constexpr int Dim = Kernel::dim;
    const int K = static_cast<int>(std::ceil(2.0 * h / a)) + 1;
    int count = 1;
    for (int d = 0; d < Dim; ++d)
        count *= 2 * K + 1;
    double rho = 0.0;
    for (int c = 0; c < count; ++c) {
        int rest = c;
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
            const double k = rest % (2 * K + 1) - K;
            rest /= 2 * K + 1;
            r2 += k * a * k * a;
        }
        rho += m * Kernel::W(std::sqrt(r2), h);
    }
    return rho;
}

template <class Kernel>
void checkFreeStreaming(int cells, double n_ngb) {
    constexpr int Dim = Kernel::dim;
    const double a = 0.25, rho0 = 2.0;
    ParticleData ics;
    ics.dimension = Dim;
    ics.box.assign(Dim, cells * a);
    std::size_t n = 1;
    for (int d = 0; d < Dim; ++d)
        n *= cells;
    const double velocity[3] = {0.37, -0.21, 0.13};
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t rest = k;
        for (int d = 0; d < 3; ++d) {
            ics.coordinates.push_back(d < Dim ? (rest % cells + 0.5) * a : 0.0);
            ics.velocities.push_back(d < Dim ? velocity[d] : 0.0);
            rest /= cells;
        }
        ics.masses.push_back(rho0 * std::pow(a, Dim));
        ics.internal_energy.push_back(1.5);
        ics.ids.push_back(static_cast<std::int64_t>(k + 1));
    }
    // Start 20% off the answer so that the h iteration has work to do.
    const double h0 = 1.2 * Kernel::hForNeighbours(n_ngb, 1.0 / std::pow(a, Dim));
    kernels::SphParams params;
    params.eos.gamma = 5.0 / 3.0;
    params.neighbours = n_ngb;
    params.h_tolerance = 1e-8;
    params.formulation = kernels::Formulation::Energy;
    using Scheme = SphScheme<Kernel, false>;
    Scheme scheme(params);
    Box<Dim> box;
    for (int d = 0; d < Dim; ++d)
        box.length[d] = ics.box[d];
    HydroDriver<Dim> driver(
        box, io::particlesFromHost<Dim>(ics, scheme.fields(), scheme.ghostFields(), h0), 0.1,
        Scheme::criterion);
    driver.rebuildNeighbors();
    scheme.initialise(driver);
    const double h =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), driver.particles().h)(0);
    // N(h) = V_d (2h)^d sum_k W(a |k|, h) must meet the target to the iteration's tolerance.
    const double n_sum = exactLatticeDensity<Kernel>(a, 1.0, h);
    EXPECT_NEAR(kernels::neighbourNumber<Dim>(h, n_sum), n_ngb, 1e-8 * n_ngb);
    const double expected = exactLatticeDensity<Kernel>(a, ics.masses[0], h);

    const IndexView<> all = allIndices("test::all", driver.particles().nLocal());
    for (int step = 0; step <= 5; ++step) {
        if (step > 0) {
            drift(driver.particles(),
                  0.7 * a); // not a lattice vector: positions leave the lattice sites
            driver.rebuildNeighbors(false);
            scheme.density(driver, all, TimeLine{}, 0);
            scheme.thermodynamics(driver, all);
        }
        const auto rho = Kokkos::create_mirror_view_and_copy(
            Kokkos::HostSpace(), driver.particles().single(Field::Density));
        const auto P = Kokkos::create_mirror_view_and_copy(
            Kokkos::HostSpace(), driver.particles().single(Field::Pressure));
        const auto hs =
            Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), driver.particles().h);
        for (Index i = 0; i < driver.particles().nLocal(); ++i) {
            // Round-off only: positions carry ~1e-16 relative error after drifting and wrapping,
            // and every particle solves the same h equation; rho is stored in float (2^-24).
            ASSERT_NEAR(hs(i), h, 1e-10 * h) << "step " << step << " i " << i;
            const double rho_tol = 1e-9 + 0.5 * std::numeric_limits<float>::epsilon();
            ASSERT_NEAR(rho(i), expected, rho_tol * expected) << "step " << step << " i " << i;
            ASSERT_NEAR(P(i), 2.0 / 3.0 * rho(i) * 1.5, rho_tol * expected); // P in float too
        }
    }
    const auto totals = analysis::totals(driver.particles(), driver.comm());
    EXPECT_NEAR(totals.mass, rho0 * box.volume(), 1e-12 * rho0 * box.volume());
}

using namespace billow::kernels;
TEST(FreeStreaming, LatticeDensityIsExact1dCubicSpline) {
    checkFreeStreaming<SmoothingKernel<CubicSplineDef, 1>>(64, 5.0);
}
TEST(FreeStreaming, LatticeDensityIsExact2dWendlandC6) {
    checkFreeStreaming<SmoothingKernel<WendlandC6Def, 2>>(24, 40.0);
}
TEST(FreeStreaming, LatticeDensityIsExact3dQuinticSpline) {
    checkFreeStreaming<SmoothingKernel<QuinticSplineDef, 3>>(12, 64.0);
}
TEST(FreeStreaming, LatticeDensityIsExact3dWendlandC6At295) {
    checkFreeStreaming<SmoothingKernel<WendlandC6Def, 3>>(14, 295.0);
}

} // namespace
