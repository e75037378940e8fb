//! \brief The KHI diagnostics on hand-built particle sets with known answers: billow height and
//! interface width of a layered set, mode amplitude of an exact mode, energies and entropy,
//! mixed fraction, the erf fit on an exact (and a noisy) profile, the growth-rate fit, and
//! the whole-run CSV summary.
#include "analysis/KhiDiagnostics.hpp"
#include "analysis/ErfFit.hpp"
#include "analysis/KhiAnalysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace {

using namespace billow;
using namespace billow::analysis;

// A 2D lattice of nx x ny particles in a box L x L (cell centres), unit masses and h, rho 1,
// u 1, P 2/3, at rest; tests then set the fields they need.
ParticleData lattice(int nx, int ny, double L) {
    ParticleData p;
    p.dimension = 2;
    p.box = {L, L};
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            p.coordinates.insert(p.coordinates.end(),
                                 {(i + 0.5) * L / nx, (j + 0.5) * L / ny, 0.0});
            p.velocities.insert(p.velocities.end(), {0.0, 0.0, 0.0});
            p.masses.push_back(1.0);
            p.internal_energy.push_back(1.0);
            p.smoothing_length.push_back(1.0);
            p.ids.push_back(static_cast<std::int64_t>(p.ids.size() + 1));
        }
    p.extra.push_back({"Density", 1, std::vector<double>(p.size(), 1.0)});
    p.extra.push_back({"Pressure", 1, std::vector<double>(p.size(), 2.0 / 3.0)});
    return p;
}

double& density(ParticleData& p, std::size_t k) {
    return p.extra[0].data[k];
}

KhiOptions params() {
    KhiOptions a;
    a.interface = 25.0; // box 100: the inner layer is 25 < y < 75
    a.wavelength = 50.0;
    return a;
}

// 200 rows over L = 100: rows every 0.5; 100 height bins of 0.5 in the upper half.
TEST(KhiDiagnostics, BillowHeightOfAMixedBand) {
    auto p0 = lattice(4, 200, 100.0);
    const auto ref = referenceOf(frameOf(p0, "t0"), params());
    EXPECT_EQ(ref.inner_ids.size(), 4u * 100u);
    // Sharp interface on a bin edge: height 0.
    EXPECT_NEAR(billowHeight(frameOf(p0, "t0"), ref, 100, 0.95), 0.0, 1e-12);
    // Swap inner and outer particles row by row in 71 < y < 79 (the band of 16 rows is half
    // and half mixed): the pure bins end at 71 and start at 79, height 8.
    auto p = p0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const double y = p.coordinates[3 * k + 1];
        const int column = static_cast<int>(k % 4);
        if (y > 71.0 && y < 79.0 && column < 2)
            p.ids[k] = y < 75.0 ? p.ids[k] + 4 * 16 : p.ids[k] - 4 * 16; // other colour
    }
    EXPECT_NEAR(billowHeight(frameOf(p, "t1"), ref, 100, 0.95), 8.0, 1e-9);
}

TEST(KhiDiagnostics, ModeAmplitudeOfAnExactMode) {
    auto p = lattice(100, 100, 100.0); // 2 wavelengths along x
    const double A = 0.3;
    for (std::size_t k = 0; k < p.size(); ++k)
        p.velocities[3 * k + 1] = A * std::sin(2.0 * M_PI * p.coordinates[3 * k] / 50.0 + 0.4);
    const auto f = frameOf(p, "mode");
    const auto ref = referenceOf(f, params());
    // sum v sin / sum w = A <sin^2> and likewise for cos: M = 2 (A / 2) = A, any phase.
    EXPECT_NEAR(modeAmplitude(f, ref, false), A, 1e-12);
    EXPECT_NEAR(modeAmplitude(f, ref, true), A, 1e-12);
    // A mode of another wavelength projects to ~0.
    for (std::size_t k = 0; k < p.size(); ++k)
        p.velocities[3 * k + 1] = A * std::sin(2.0 * M_PI * p.coordinates[3 * k] / 25.0);
    EXPECT_NEAR(modeAmplitude(frameOf(p, "other"), ref, false), 0.0, 1e-12);
}

TEST(KhiDiagnostics, EnergiesAndEntropy) {
    auto p = lattice(2, 2, 1.0);
    for (std::size_t k = 0; k < p.size(); ++k) {
        p.velocities[3 * k] = 1.0;
        p.velocities[3 * k + 1] = k < 2 ? 2.0 : 0.0;
        p.masses[k] = k < 2 ? 1.0 : 3.0;
        p.internal_energy[k] = k < 2 ? 4.0 : 8.0;
        density(p, k) = k < 2 ? 1.0 : 2.0;
    }
    const auto e = energies(frameOf(p, "e"), 5.0 / 3.0);
    // Mass weights 1, 1, 3, 3 over 8.
    EXPECT_NEAR(e.kinetic, (2 * 2.5 + 6 * 0.5) / 8.0, 1e-15);
    EXPECT_NEAR(e.kinetic_y, (2 * 2.0) / 8.0, 1e-15);
    EXPECT_NEAR(e.internal, (2 * 4.0 + 6 * 8.0) / 8.0, 1e-15);
    EXPECT_NEAR(e.total, e.kinetic + e.internal, 1e-15);
    // Volumes 1, 1, 1.5, 1.5; A = P / rho^gamma with P = 2/3.
    const double A1 = 2.0 / 3.0, A2 = 2.0 / 3.0 / std::pow(2.0, 5.0 / 3.0);
    EXPECT_NEAR(e.entropy, (2 * A1 + 3 * A2) / 5.0, 1e-15);
    EXPECT_NEAR(e.log_entropy, (2 * std::log(A1) + 6 * std::log(A2)) / 8.0, 1e-15);
}

TEST(KhiDiagnostics, InterfaceWidthAndMixedFraction) {
    auto p = lattice(4, 200, 100.0);
    // Dense 2 below y = 70, light 1 above y = 80, a linear ramp between; rows every 0.5.
    for (std::size_t k = 0; k < p.size(); ++k) {
        const double y = p.coordinates[3 * k + 1];
        const double yp = std::abs(y - 50.0);
        density(p, k) = yp < 20.0 ? 2.0 : (yp > 30.0 ? 1.0 : 2.0 - (yp - 20.0) / 10.0);
    }
    const auto f = frameOf(p, "width");
    auto prm = params();
    const auto ref = referenceOf(f, prm);
    // 20 density bins of 0.05: dense >= 1.95 (y' < 20.5), light <= 1.05 (y' > 29.5). With 100
    // y bins of 0.5 the highest dense bin ends at 20.5, the lowest light bin starts at 29.5.
    EXPECT_NEAR(interfaceWidth(f, ref, 20, 100), 9.0, 1e-9);
    // Mixed: strictly between the layer means (of |y'| < 25 and beyond) +- 10% of the jump.
    double lo = 0.0, hi = 0.0, n_lo = 0.0, n_hi = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const bool inner = std::abs(p.coordinates[3 * k + 1] - 50.0) < 25.0;
        (inner ? hi : lo) += density(p, k);
        (inner ? n_hi : n_lo) += 1.0;
    }
    lo /= n_lo;
    hi /= n_hi;
    std::size_t mixed = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
        mixed += density(p, k) > lo + 0.1 * (hi - lo) && density(p, k) < hi - 0.1 * (hi - lo);
    EXPECT_GT(mixed, 0u);
    EXPECT_DOUBLE_EQ(mixedFraction(f, ref, 0.1), static_cast<double>(mixed) / p.size());
}

TEST(KhiDiagnostics, ErfFitRecoversNu) {
    std::vector<double> y, v;
    const double nu = 29.38, t = 2.0, v_0 = 40.0;
    for (int k = 0; k < 127; ++k) {
        y.push_back(-64.0 + (k + 0.5) * 128.0 / 127.0);
        v.push_back(3.0 + v_0 * std::erf(y.back() / (2.0 * std::sqrt(nu * t))));
    }
    const auto exact = fitErfViscosity(y, v, t, v_0, 3.0);
    ASSERT_TRUE(exact.converged);
    EXPECT_NEAR(exact.nu, nu, 1e-6 * nu);
    EXPECT_LT(exact.rms, 1e-6);
    // Noise of 2% of v_0 per bin moves nu by a few percent at most.
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.02 * v_0);
    for (auto& value : v)
        value += noise(rng);
    const auto noisy = fitErfViscosity(y, v, t, v_0, 3.0);
    ASSERT_TRUE(noisy.converged);
    EXPECT_NEAR(noisy.nu, nu, 0.05 * nu);
}

TEST(KhiDiagnostics, GrowthRateFitAndRunSummary) {
    const std::vector<double> t{0.0, 0.5, 1.0, 1.5, 2.0};
    std::vector<double> y;
    for (double ti : t)
        y.push_back(0.3 + 1.7 * ti);
    EXPECT_NEAR(fittedSlope(t, y, 0.4, 2.0), 1.7, 1e-12);
    EXPECT_TRUE(std::isnan(fittedSlope(t, y, 1.9, 2.0)));

    // A run whose v_y mode grows as exp(sigma t): both growth estimates give sigma.
    auto prm = params();
    prm.growth_from = 0.0;
    prm.growth_to = 1.0;
    KhiAnalysis run(prm, 5.0 / 3.0);
    const double sigma = 2.5;
    for (int s = 0; s <= 4; ++s) {
        auto p = lattice(100, 40, 100.0);
        p.time = 0.25 * s;
        for (std::size_t k = 0; k < p.size(); ++k)
            p.velocities[3 * k + 1] = 1e-3 * std::exp(sigma * p.time) *
                                      std::sin(2.0 * M_PI * p.coordinates[3 * k] / 50.0);
        run.add(p, "frame");
    }
    const auto summary = run.summary();
    EXPECT_NEAR(summary.mode_growth, sigma, 1e-9);
    EXPECT_NEAR(summary.energy_growth, sigma, 1e-9);
    const auto dir = std::filesystem::temp_directory_path() / "billow_khi_summary_test";
    std::filesystem::create_directories(dir);
    run.write(dir.string());
    std::ifstream height(dir / "khi_height.csv");
    std::string header;
    std::getline(height, header);
    EXPECT_EQ(header, "time,height");
    EXPECT_TRUE(std::filesystem::exists(dir / "khi_summary.csv"));
    std::filesystem::remove_all(dir);
}

} // namespace
