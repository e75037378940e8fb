//! \brief Documentation helper: prints the exact reference solutions the validation compares
//! against, as CSV, for docs/plots/sph_validation.py.
//! Usage: billow_exact_profiles sod GAMMA T X0   (x, rho, u, p over [x0 - 1, x0 + 1])
//!        billow_exact_profiles tube GAMMA T X0 RHO_L U_L P_L RHO_R U_R P_R   (any tube, same)
//!        billow_exact_profiles sedov GAMMA T     (r, rho, v_r, p in 3D for E = rho0 = 1)
#include "analysis/SedovSolution.hpp"
#include "analysis/ShockTube.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
    using namespace billow;
    const std::string what = argc > 1 ? argv[1] : "";
    const bool sod = what == "sod" && argc == 5;
    if (sod || (what == "tube" && argc == 11)) {
        const double gamma = std::atof(argv[2]), t = std::atof(argv[3]), x0 = std::atof(argv[4]);
        kernels::riemann::Primitive1d L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
        if (!sod) {
            L = {std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7])};
            R = {std::atof(argv[8]), std::atof(argv[9]), std::atof(argv[10])};
        }
        const analysis::ShockTube tube(L, R, gamma, x0);
        std::printf("x,rho,u,p\n");
        for (int k = 0; k <= 2000; ++k) {
            const double x = x0 - 1.0 + k * 1e-3;
            const auto w = tube.at(x, t);
            std::printf("%.6f,%.8g,%.8g,%.8g\n", x, w.rho, w.u, w.p);
        }
        return 0;
    }
    if (what == "sedov" && argc == 4) {
        const double gamma = std::atof(argv[2]), t = std::atof(argv[3]);
        const analysis::SedovSolution blast(3, gamma, 1.0, 1.0);
        std::printf("r,rho,v_r,p\n");
        for (int k = 0; k <= 1000; ++k) {
            const double r = k * 5e-4;
            const auto s = blast.at(r, t);
            std::printf("%.6f,%.8g,%.8g,%.8g\n", r, s.rho, s.v_r, s.p);
        }
        return 0;
    }
    std::fprintf(stderr, "usage: billow_exact_profiles sod GAMMA T X0 | tube GAMMA T X0 RHO_L U_L "
                         "P_L RHO_R U_R P_R | sedov GAMMA T\n");
    return 2;
}
