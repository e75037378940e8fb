//! \brief The erf fit of thesis eq. 3.5 (parameterised by s = sqrt(nu), so nu >= 0).
#include "analysis/ErfFit.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>

namespace billow::analysis {

namespace {

//! Residuals r_k(s) = v_mean + v_0 erf(y_k / (2 s sqrt(t))) - v_k and their derivative.
struct ErfResiduals {
    const std::vector<double>& y;
    const std::vector<double>& v;
    double t, v_0, v_mean;

    int values() const { return static_cast<int>(y.size()); }

    int operator()(const Eigen::VectorXd& s, Eigen::VectorXd& r) const {
        const double w = 2.0 * std::abs(s(0)) * std::sqrt(t);
        for (int k = 0; k < values(); ++k)
            r(k) = v_mean + v_0 * std::erf(y[k] / w) - v[k];
        return 0;
    }

    int df(const Eigen::VectorXd& s, Eigen::MatrixXd& J) const {
        const double a = std::abs(s(0)) > 1e-300 ? std::abs(s(0)) : 1e-300;
        const double w = 2.0 * a * std::sqrt(t);
        const double sign = s(0) < 0.0 ? -1.0 : 1.0;
        for (int k = 0; k < values(); ++k) {
            const double z = y[k] / w;
            // d erf(z) / ds = 2 / sqrt(pi) exp(-z^2) (-z / s).
            J(k, 0) = sign * v_0 * 2.0 / std::sqrt(M_PI) * std::exp(-z * z) * (-z / a);
        }
        return 0;
    }
};

} // namespace

ErfFit fitErfViscosity(const std::vector<double>& y, const std::vector<double>& v, double t,
                       double v_0, double v_mean) {
    ErfFit fit;
    if (y.size() < 2 || !(t > 0.0) || !(std::abs(v_0) > 0.0))
        return fit;
    // First guess from the width over which |v - v_mean| < v_0 / 2: erf(z) = 1/2 at z = 0.4769.
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (std::size_t k = 0; k < y.size(); ++k)
        if (std::abs(v[k] - v_mean) < 0.5 * std::abs(v_0)) {
            lo = any ? std::min(lo, y[k]) : y[k];
            hi = any ? std::max(hi, y[k]) : y[k];
            any = true;
        }
    const double spacing = std::abs(y.back() - y.front()) / static_cast<double>(y.size() - 1);
    const double half_width = std::max(0.5 * (hi - lo), 0.5 * spacing);
    const double s0 = half_width / (2.0 * 0.4769 * std::sqrt(t));

    ErfResiduals residuals{y, v, t, v_0, v_mean};
    Eigen::VectorXd s(1);
    s(0) = s0;
    Eigen::LevenbergMarquardt<ErfResiduals> solver(residuals);
    solver.parameters.xtol = 1e-12;
    solver.parameters.ftol = 1e-14;
    solver.parameters.maxfev = 400;
    const auto status = solver.minimize(s);
    fit.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                    status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                    status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                    status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall ||
                    status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
                    status == Eigen::LevenbergMarquardtSpace::FtolTooSmall;
    fit.nu = s(0) * s(0);
    Eigen::VectorXd r(residuals.values());
    residuals(s, r);
    fit.rms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
    return fit;
}

} // namespace billow::analysis
