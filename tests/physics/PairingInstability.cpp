//! \brief The pairing instability (Schuessler & Schmitt 1981; Dehnen & Aly 2012; thesis 2.3.3
//! and appendix B): on a gently perturbed lattice at ~295 neighbours, the cubic spline's
//! particles collapse into pairs while Wendland C6's lattice stays regular.
#include "support/SceneRun.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace billow::test;

// Nearest-neighbour distance of every particle in the periodic unit box, in lattice spacings.
std::vector<double> nearestNeighbourDistances(const SnapshotData& s, double spacing) {
    const std::size_t n = s.size();
    std::vector<double> d(n, 1e300);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            if (i == j)
                continue;
            double r2 = 0.0;
            for (int c = 0; c < 3; ++c) {
                double dx = s.x[3 * i + c] - s.x[3 * j + c];
                dx -= std::round(dx); // unit box
                r2 += dx * dx;
            }
            d[i] = std::min(d[i], r2);
        }
    for (auto& v : d)
        v = std::sqrt(v) / spacing;
    std::sort(d.begin(), d.end());
    return d;
}

// A particle is "paired" when its nearest neighbour is closer than 0.6 lattice spacings: the
// initial jitter (5% of a spacing per coordinate) keeps every distance above 0.9.
TEST(PairingInstability, CubicSplinePairsAndWendlandC6DoesNotAt295Neighbours) {
    const double spacing = 0.0625;
    const auto cubic = runScene("pairing/lattice_295.yaml", {}, "pairing_cubic");
    const auto wendland =
        runScene("pairing/lattice_295.yaml", {"hydro.kernel=wendland_c6"}, "pairing_wc6");
    const auto d_cubic = nearestNeighbourDistances(cubic.final, spacing);
    const auto d_wendland = nearestNeighbourDistances(wendland.final, spacing);
    const auto percentile = [](const std::vector<double>& d, double q) {
        return d[static_cast<std::size_t>(q * (d.size() - 1))];
    };
    std::printf("nearest neighbour / spacing at t = 2: cubic spline min %.3f, 1%% %.3f, median "
                "%.3f; Wendland C6 min %.3f, 1%% %.3f, median %.3f\n",
                d_cubic.front(), percentile(d_cubic, 0.01), percentile(d_cubic, 0.5),
                d_wendland.front(), percentile(d_wendland, 0.01), percentile(d_wendland, 0.5));
    EXPECT_LT(percentile(d_cubic, 0.01), 0.6) << "the cubic spline should form pairs";
    EXPECT_GT(d_wendland.front(), 0.9) << "Wendland C6 should keep the lattice regular";
}

} // namespace
