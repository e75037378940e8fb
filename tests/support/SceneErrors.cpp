//! \brief Gresho and Sedov errors (SceneErrors.hpp).
#include "support/SceneErrors.hpp"

#include "scenes/Gresho.hpp"

#include <cmath>
#include <vector>

namespace billow::test {

namespace {

// Distances from the box centre, in the first `dim` coordinates.
std::vector<double> radii(const SnapshotData& s, int dim) {
    std::vector<double> r(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        double r2 = 0.0;
        for (int d = 0; d < dim; ++d)
            r2 += (s.x[3 * i + d] - 0.5) * (s.x[3 * i + d] - 0.5);
        r[i] = std::sqrt(r2);
    }
    return r;
}

constexpr double kSedovFitRadius = 0.45; // inside the unit box's inscribed sphere

} // namespace

double greshoL1(const SnapshotData& s) {
    const auto& m = s["Masses"];
    const auto& rho = s["Density"];
    const auto r = radii(s, 2);
    double err = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double x = s.x[3 * i] - 0.5, y = s.x[3 * i + 1] - 0.5;
        const double v_phi = r[i] > 0.0 ? (-y * s.v[3 * i] + x * s.v[3 * i + 1]) / r[i] : 0.0;
        const double V = m[i] / rho[i];
        err += V * std::abs(v_phi - scenes::greshoVelocity(r[i]));
        volume += V;
    }
    return err / volume;
}

double sedovShockRadius(const SnapshotData& s, const analysis::SedovSolution& exact) {
    const auto& rho = s["Density"];
    const auto r = radii(s, 3);
    double best = 0.0, best_error = 1e300;
    for (double R = 0.2; R < kSedovFitRadius; R += 0.0005) {
        // R = xi0 (E t^2 / rho0)^(1/5) with E = rho0 = 1.
        const double t = std::pow(R / exact.xi0(), 2.5);
        double error = 0.0;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (r[i] < kSedovFitRadius)
                error += std::abs(rho[i] - exact.at(r[i], t).rho);
        if (error < best_error) {
            best_error = error;
            best = R;
        }
    }
    return best;
}

double sedovDensityL1(const SnapshotData& s, const analysis::SedovSolution& exact) {
    const auto& m = s["Masses"];
    const auto& rho = s["Density"];
    const auto r = radii(s, 3);
    double err = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (r[i] < kSedovFitRadius) {
            const double V = m[i] / rho[i];
            err += V * std::abs(rho[i] - exact.at(r[i], s.time).rho);
            volume += V;
        }
    return err / volume;
}

} // namespace billow::test
