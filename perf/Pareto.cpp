//! \brief The accuracy-cost sweep behind perf/pareto: every validation scene over schemes,
//! kernels, neighbour numbers and resolutions, each run's error against the scene's exact
//! reference and its wall time, one CSV row per run.
//!
//! Usage: billow_pareto [--quick] [--scene NAME] OUTFILE.csv
//!   --quick: the coarsest resolution of two scenes and two configurations (CI proves it runs)
//! Runs go to scene_* directories under the working directory. Nothing here asserts a time.
#include "analysis/LinearTheory.hpp"
#include "analysis/SedovSolution.hpp"
#include "io/AtomicFile.hpp"
#include "support/SceneErrors.hpp"
#include "support/SceneRun.hpp"
#include "support/ShockTubeErrors.hpp"

#include <Kokkos_Core.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace billow;
using namespace billow::test;

//! One scheme configuration: deck overrides and the neighbour number of its 3D form.
struct Configuration {
    std::string name;                   //!< label in the CSV and plots
    std::vector<std::string> overrides; //!< hydro, viscosity, conductivity and mfm keys
    double neighbours_3d;               //!< neighbours inside the support radius in 3D
    bool in_quick = false;              //!< part of the --quick subset
};

//! The neighbour number with the support radius (in spacings) of `n3d` in 3D:
//! H / a = (3 n3d / 4 pi)^(1/3), N_1D = 2 H / a, N_2D = pi (H / a)^2 (docs/kernels.md).
double neighboursIn(int dim, double n3d) {
    const double H = std::cbrt(3.0 * n3d / (4.0 * M_PI));
    return dim == 3 ? n3d : (dim == 2 ? M_PI * H * H : 2.0 * H);
}

//! The configurations compared. SPH: the thesis' final one (Wendland C6 at 295, Cullen-Dehnen
//! switch, time-dependent conductivity), the same at 64 neighbours, and Gadget-2's standard
//! (cubic spline 64, constant viscosity with Balsara, no conductivity); MFM: cubic spline 32
//! with each slope limiter (HLLC).
std::vector<Configuration> configurations() {
    const std::vector<std::string> thesis_sph{"hydro.scheme=sph", "hydro.kernel=wendland_c6",
                                              "viscosity.mode=cullen_dehnen",
                                              "conductivity.mode=time_dependent"};
    auto mfm = [](const std::string& limiter) {
        return std::vector<std::string>{"hydro.scheme=mfm", "hydro.kernel=cubic_spline",
                                        "mfm.riemann=hllc", "mfm.limiter=" + limiter};
    };
    return {
        {"SPH WC6 295 (thesis)", thesis_sph, 295.0, true},
        {"SPH WC6 64", thesis_sph, 64.0},
        {"SPH cubic 64 (Gadget-2)",
         {"hydro.scheme=sph", "hydro.kernel=cubic_spline", "viscosity.mode=constant",
          "conductivity.mode=off"},
         64.0},
        {"MFM cubic 32 Springel", mfm("springel"), 32.0, true},
        {"MFM cubic 32 GIZMO", mfm("gizmo"), 32.0},
    };
}

//! A validation scene: its deck, dimension, resolutions (coarse to fine), fixed overrides and
//! its error measure of a finished run.
struct Scene {
    std::string name;                             //!< CSV name (pareto_<name>.png)
    std::string deck;                             //!< under inputs/
    int dim;                                      //!< spatial dimension
    bool in_quick;                                //!< part of the --quick subset (coarsest only)
    std::vector<double> spacings;                 //!< scene.initial_conditions.spacing values
    std::vector<std::string> overrides;           //!< applied to every run
    std::string error_name;                       //!< what `error` measures
    std::function<double(const SceneRun&)> error; //!< the error of one run
};

std::vector<Scene> scenes() {
    const analysis::SedovSolution sedov(3, 5.0 / 3.0, 1.0, 1.0);
    const double sigma_ramp = analysis::rayleighRampGrowthRate(0.5, 0.0317, 4.0 * M_PI);
    const double nu_layer = 29.38; // thesis table 4.1, shear fraction 1e-3 at 3e7 K
    return {
        {"sod_1d",
         "sod/sod_1d.yaml",
         1,
         true,
         {1.0 / 200, 1.0 / 400, 1.0 / 800, 1.0 / 1600},
         {"time.step_mode=global"},
         "L1(rho) against the exact Riemann solution",
         [](const SceneRun& r) { return tubeErrors(r.final, kSodLeft, kSodRight, 1.4, 1.0).rho; }},
        {"sod_3d",
         "sod/sod_3d.yaml",
         3,
         false,
         {1.0 / 24, 1.0 / 32, 1.0 / 40},
         {"time.step_mode=global"},
         "L1(rho) against the exact Riemann solution",
         [](const SceneRun& r) {
             return tubeErrors(r.final, kSodLeft, kSodRight, 5.0 / 3.0, 1.0).rho;
         }},
        {"sedov_3d",
         "sedov/sedov_3d.yaml",
         3,
         false,
         {1.0 / 24, 1.0 / 32, 1.0 / 40},
         {"time.step_mode=global"},
         "L1(rho) / rho_0 against the Sedov similarity solution",
         [sedov](const SceneRun& r) { return sedovDensityL1(r.final, sedov); }},
        {"gresho_2d",
         "gresho/gresho_2d.yaml",
         2,
         true,
         {1.0 / 24, 1.0 / 32, 1.0 / 48, 1.0 / 64},
         {"time.step_mode=global"},
         "L1(v_phi) against the stationary vortex",
         [](const SceneRun& r) { return greshoL1(r.final); }},
        {"khi_ramp_2d",
         "khi/shear_ramp_2d.yaml",
         2,
         false,
         {1.0 / 32, 1.0 / 64, 1.0 / 128},
         {},
         "|sigma - sigma_Rayleigh| / sigma_Rayleigh of the mode amplitude",
         [sigma_ramp](const SceneRun& r) {
             return std::abs(readKhiSummary(r.directory).at("mode_growth_rate") - sigma_ramp) /
                    sigma_ramp;
         }},
        {"shear_layer_2d",
         "khi/shear_layer_2d.yaml",
         2,
         false,
         {4.0, 2.0, 1.0},
         {},
         "|nu_fit - nu| / nu of the erf fit (thesis eq. 3.5)",
         [nu_layer](const SceneRun& r) {
             return std::abs(readKhiSummary(r.directory).at("nu_mean") - nu_layer) / nu_layer;
         }},
    };
}

std::string setting(const std::string& key, double value) {
    char s[96];
    std::snprintf(s, sizeof(s), "%s=%.17g", key.c_str(), value);
    return s;
}

// Lower-case letters and digits of `name`, '_' for the rest: a directory tag.
std::string tagOf(const std::string& name) {
    std::string tag;
    for (const char c : name)
        tag += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
    return tag;
}

int sweep(bool quick, const std::string& only, const std::string& out) {
    std::ostringstream csv;
    csv << "scene,error_measure,configuration,spacing,particles,error,seconds\n";
    for (auto scene : scenes()) {
        if ((!only.empty() && scene.name != only) || (quick && !scene.in_quick))
            continue;
        if (quick)
            scene.spacings.resize(1);
        for (const auto& config : configurations()) {
            if (quick && !config.in_quick)
                continue;
            for (const double dx : scene.spacings) {
                auto overrides = scene.overrides;
                overrides.insert(overrides.end(), config.overrides.begin(), config.overrides.end());
                overrides.push_back(
                    setting("hydro.neighbours", neighboursIn(scene.dim, config.neighbours_3d)));
                overrides.push_back(setting("scene.initial_conditions.spacing", dx));
                const auto run = runScene(scene.deck, overrides,
                                          scene.name + "_" + tagOf(config.name) + "_" +
                                              std::to_string(static_cast<int>(1.0 / dx * 1e3)));
                const double error = scene.error(run);
                std::printf("pareto: %s, %s, spacing %.5g, %zu particles: error %.4e in %.2f s\n",
                            scene.name.c_str(), config.name.c_str(), dx, run.final.size(), error,
                            run.seconds);
                std::fflush(stdout);
                char row[512];
                std::snprintf(row, sizeof(row), "%s,%s,%s,%.17g,%zu,%.17g,%.6g\n",
                              scene.name.c_str(), scene.error_name.c_str(), config.name.c_str(), dx,
                              run.final.size(), error, run.seconds);
                csv << row;
            }
        }
    }
    io::writeTextAtomically(out, csv.str());
    std::printf("pareto: wrote %s\n", out.c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Kokkos::ScopeGuard kokkos(argc, argv);
    bool quick = false;
    std::string only, out;
    for (int k = 1; k < argc; ++k) {
        const std::string arg = argv[k];
        if (arg == "--quick")
            quick = true;
        else if (arg == "--scene" && k + 1 < argc)
            only = argv[++k];
        else if (!arg.empty() && arg[0] != '-')
            out = arg;
    }
    if (out.empty()) {
        std::fprintf(stderr, "usage: billow_pareto [--quick] [--scene NAME] OUTFILE.csv\n");
        return 2;
    }
    return sweep(quick, only, out);
}
