//! \brief Rows, summary and CSV output of the KHI diagnostics.
#include "analysis/KhiAnalysis.hpp"

#include "analysis/ErfFit.hpp"
#include "io/AtomicFile.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>

namespace billow::analysis {

namespace {

std::string number(double x) {
    char s[32];
    std::snprintf(s, sizeof(s), "%.10g", x);
    return s;
}

} // namespace

KhiAnalysis::KhiAnalysis(const KhiOptions& params, double gamma) : _params(params), _gamma(gamma) {}

void KhiAnalysis::add(const ParticleData& data, const std::string& source) {
    const KhiFrame f = frameOf(data, source);
    if (!_reference)
        _reference = referenceOf(f, _params);
    const KhiReference& ref = *_reference;
    KhiRow row;
    row.time = f.time;
    row.height = billowHeight(f, ref, _params.height_bins, _params.purity);
    row.mode = modeAmplitude(f, ref, _params.mode_sum == ModeSum::McNally);
    row.energy = energies(f, _gamma);
    row.width = interfaceWidth(f, ref, _params.width_density_bins, _params.width_bins);
    row.mixed = mixedFraction(f, ref, _params.mixed_threshold);
    row.nu = kNaN;
    row.nu_rms = kNaN;
    const double dt0 = f.time - (_rows.empty() ? f.time : _rows.front().time);
    if (dt0 > 0.0) {
        std::vector<double> y, v_x;
        shearProfile(f, ref, _params.erf_bins, y, v_x);
        const ErfFit fit = fitErfViscosity(y, v_x, dt0, 0.5 * (ref.v_outer - ref.v_inner),
                                           0.5 * (ref.v_outer + ref.v_inner));
        if (fit.converged) {
            row.nu = fit.nu;
            row.nu_rms = fit.rms;
        }
    }
    row.diffusion_bound = diffusionBoundFraction(f);
    _rows.push_back(row);
}

KhiSummary KhiAnalysis::summary() const {
    KhiSummary s;
    if (_rows.empty())
        return s;
    const double t0 = _rows.front().time;
    s.growth_from = _params.growth_from;
    s.growth_to = _params.growth_to > 0.0 ? _params.growth_to : _rows.back().time;
    std::vector<double> t, ln_M, ln_E;
    double nu_sum = 0.0;
    for (const auto& r : _rows) {
        t.push_back(r.time);
        ln_M.push_back(r.mode > 0.0 ? std::log(r.mode) : kNaN);
        ln_E.push_back(r.energy.kinetic_y > 0.0 ? std::log(r.energy.kinetic_y) : kNaN);
        if (r.time > t0 && r.time - t0 <= _params.erf_until && std::isfinite(r.nu)) {
            nu_sum += r.nu;
            ++s.nu_fits;
        }
    }
    s.mode_growth = fittedSlope(t, ln_M, s.growth_from, s.growth_to);
    s.energy_growth = 0.5 * fittedSlope(t, ln_E, s.growth_from, s.growth_to);
    s.nu_mean = s.nu_fits > 0 ? nu_sum / s.nu_fits : kNaN;
    return s;
}

void KhiAnalysis::write(const std::string& directory) const {
    namespace fs = std::filesystem;
    auto table = [&](const char* name, const std::string& header,
                     const std::function<std::string(const KhiRow&)>& columns) {
        std::string text = header + "\n";
        for (const auto& r : _rows)
            text += number(r.time) + "," + columns(r) + "\n";
        io::writeTextAtomically((fs::path(directory) / name).string(), text);
    };
    table("khi_height.csv", "time,height", [](const KhiRow& r) { return number(r.height); });
    table("khi_mode.csv", "time,mode_amplitude", [](const KhiRow& r) { return number(r.mode); });
    table("khi_energy.csv",
          "time,kinetic,kinetic_y,internal,total,entropy_per_volume,mean_log_entropy",
          [](const KhiRow& r) {
              const auto& e = r.energy;
              return number(e.kinetic) + "," + number(e.kinetic_y) + "," + number(e.internal) +
                     "," + number(e.total) + "," + number(e.entropy) + "," + number(e.log_entropy);
          });
    table("khi_width.csv", "time,interface_width", [](const KhiRow& r) { return number(r.width); });
    table("khi_mixing.csv", "time,mixed_fraction", [](const KhiRow& r) { return number(r.mixed); });
    table("khi_viscosity.csv", "time,nu_fit,fit_rms,diffusion_bound_fraction", [](const KhiRow& r) {
        return number(r.nu) + "," + number(r.nu_rms) + "," + number(r.diffusion_bound);
    });
    const KhiSummary s = summary();
    io::writeTextAtomically((fs::path(directory) / "khi_summary.csv").string(),
                            "quantity,value\ngrowth_from," + number(s.growth_from) +
                                "\ngrowth_to," + number(s.growth_to) + "\nmode_growth_rate," +
                                number(s.mode_growth) + "\nvy_energy_growth_rate," +
                                number(s.energy_growth) + "\nnu_mean," + number(s.nu_mean) +
                                "\nnu_fits," + std::to_string(s.nu_fits) + "\n");
}

} // namespace billow::analysis
