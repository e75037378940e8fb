//! \brief Free streaming of a uniform periodic lattice: the SPH density of every particle must
//! stay equal to the exact lattice sum rho = m sum_k W(a |k|, h) (thesis eq. 1.44) at all times,
//! since a uniform translation changes no distance. Exercises drift, wrap, halo, cell sort,
//! neighbour list and the generic pass together.
#include "hydro/DensityScheme.hpp"
#include "smoothing/KernelList.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
    io::ParticleData ics;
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
    const double h = Kernel::hForNeighbours(n_ngb, 1.0 / std::pow(a, Dim));
    using Scheme = DensityScheme<Kernel>;
    Box<Dim> box;
    for (int d = 0; d < Dim; ++d)
        box.length[d] = ics.box[d];
    HydroDriver<Dim> driver(box, particlesFromHost<Dim>(ics, Scheme::fields(), h), 0.1);
    const double expected = exactLatticeDensity<Kernel>(a, ics.masses[0], h);

    for (int step = 0; step <= 5; ++step) {
        if (step > 0)
            driver.drift(0.7 * a); // not a lattice vector: positions leave the lattice sites
        driver.rebuildNeighbors();
        Scheme::computeHydro(driver, 5.0 / 3.0);
        const auto rho = Kokkos::create_mirror_view_and_copy(
            Kokkos::HostSpace(), driver.particles().scalar(Field::Density));
        const auto P = Kokkos::create_mirror_view_and_copy(
            Kokkos::HostSpace(), driver.particles().scalar(Field::Pressure));
        for (Index i = 0; i < driver.particles().nLocal(); ++i) {
            // Round-off only: positions carry ~1e-16 relative error after drifting and wrapping.
            ASSERT_NEAR(rho(i), expected, 1e-12 * expected) << "step " << step << " i " << i;
            ASSERT_NEAR(P(i), 2.0 / 3.0 * expected * 1.5, 1e-12 * expected);
        }
    }
    const auto totals = driver.totals();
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
