//! \brief Error norms and convergence orders shared by the validation tests.
#pragma once

#include "support/SceneRun.hpp"

#include <cmath>
#include <vector>

namespace billow::test {

//! Least-squares slope of log(error) against log(resolution length): the convergence order.
inline double convergenceOrder(const std::vector<double>& spacing,
                               const std::vector<double>& error) {
    double mx = 0.0, my = 0.0;
    const double n = static_cast<double>(spacing.size());
    for (std::size_t k = 0; k < spacing.size(); ++k) {
        mx += std::log(spacing[k]) / n;
        my += std::log(error[k]) / n;
    }
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < spacing.size(); ++k) {
        const double dx = std::log(spacing[k]) - mx;
        sxy += dx * (std::log(error[k]) - my);
        sxx += dx * dx;
    }
    return sxy / sxx;
}

//! |sum m v| / sum m |v| at the end of a run: zero up to round-off for pairwise forces.
inline double relativeMomentumError(const SnapshotData& s) {
    const auto& m = s["Masses"];
    double p[3] = {0.0, 0.0, 0.0}, scale = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        double v2 = 0.0;
        for (int d = 0; d < 3; ++d) {
            p[d] += m[i] * s.v[3 * i + d];
            v2 += s.v[3 * i + d] * s.v[3 * i + d];
        }
        scale += m[i] * std::sqrt(v2);
    }
    return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) / scale;
}

//! |E_end - E_start| / E_start of the total energy in diagnostics.csv.
inline double relativeEnergyError(const SceneRun& run) {
    const double e0 = run.diagnostics.front().at("total");
    const double e1 = run.diagnostics.back().at("total");
    return std::abs(e1 - e0) / std::abs(e0);
}

} // namespace billow::test
