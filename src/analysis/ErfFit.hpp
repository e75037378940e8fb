//! \brief Effective kinematic viscosity from a shear-layer profile: the least-squares fit of
//! v_x(y) = v_mean + v_0 erf(y / (2 sqrt(nu t))) (thesis eq. 3.5) with Eigen's
//! Levenberg-Marquardt solver, nu the only free parameter.
#pragma once

#include <vector>

namespace billow::analysis {

//! The outcome of one fit.
struct ErfFit {
    double nu = 0.0;        //!< fitted kinematic viscosity
    double rms = 0.0;       //!< root-mean-square residual of the fit
    bool converged = false; //!< whether the solver reported convergence
};

//! Fits nu to the points (y_k, v_k) at time t > 0, with y measured from the interface, v_0 the
//! half velocity jump and v_mean the mean velocity (both fixed from the initial state).
ErfFit fitErfViscosity(const std::vector<double>& y, const std::vector<double>& v, double t,
                       double v_0, double v_mean);

} // namespace billow::analysis
