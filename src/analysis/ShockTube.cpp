//! \brief Exact shock-tube profiles: host wrapper of the exact Riemann solver.
#include "analysis/ShockTube.hpp"

#include <stdexcept>
#include <string>

namespace billow::analysis {

namespace riemann = kernels::riemann;

ShockTube::ShockTube(const riemann::Primitive1d& L, const riemann::Primitive1d& R, double gamma,
                     double x0)
    : _L(L), _R(R), _gamma(gamma), _x0(x0), _star(riemann::starRegion(L, R, gamma)) {
    if (!(gamma > 1.0))
        throw std::invalid_argument("ShockTube: gamma must exceed 1, got " + std::to_string(gamma));
    if (!_star.converged)
        throw std::runtime_error("ShockTube: exact Riemann solver did not converge in " +
                                 std::to_string(_star.iterations) + " iterations");
}

riemann::Primitive1d ShockTube::at(double x, double t) const {
    if (!(t > 0.0))
        return x <= _x0 ? _L : _R;
    return riemann::sample(_L, _R, _star, _gamma, (x - _x0) / t);
}

ShockTubeProfile ShockTube::profile(const std::vector<double>& x, double t) const {
    ShockTubeProfile out;
    out.x = x;
    out.rho.reserve(x.size());
    out.u.reserve(x.size());
    out.p.reserve(x.size());
    for (const double x_k : x) {
        const riemann::Primitive1d W = at(x_k, t);
        out.rho.push_back(W.rho);
        out.u.push_back(W.u);
        out.p.push_back(W.p);
    }
    return out;
}

ShockTubeProfile shockTubeProfile(const riemann::Primitive1d& L, const riemann::Primitive1d& R,
                                  double gamma, double x0, double t, const std::vector<double>& x) {
    return ShockTube(L, R, gamma, x0).profile(x, t);
}

} // namespace billow::analysis
