//! \brief The thesis' KHI diagnostics, each a direct reading of its section's definition.
#include "analysis/KhiDiagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace billow::analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;

const Dataset* findDataset(const ParticleData& p, const std::string& name) {
    for (const auto& d : p.extra)
        if (d.name == name)
            return &d;
    return nullptr;
}

//! y' = y - L_y / 2 of particle k.
double yPrime(const KhiFrame& f, std::size_t k) {
    return f.x[3 * k + 1] - 0.5 * f.box[1];
}

//! Bin of y' in [0, L_y / 2) cut into `bins`, or -1 outside.
int upperBin(const KhiFrame& f, std::size_t k, int bins) {
    const double y = yPrime(f, k);
    const double half = 0.5 * f.box[1];
    if (!(y >= 0.0 && y < half))
        return -1;
    return std::min(bins - 1, static_cast<int>(y / half * bins));
}

//! Per-bin sums of `value(k)` and particle counts over y' in [0, L_y / 2) in `bins`.
template <class Value>
void binSums(const KhiFrame& f, int bins, const Value& value, std::vector<double>& sum,
             std::vector<double>& count) {
    sum.assign(bins, 0.0);
    count.assign(bins, 0.0);
    for (std::size_t k = 0; k < f.n; ++k) {
        const int b = upperBin(f, k, bins);
        if (b < 0)
            continue;
        sum[b] += value(k);
        count[b] += 1.0;
    }
}

} // namespace

KhiFrame frameOf(const ParticleData& p, const std::string& source) {
    KhiFrame f;
    f.dimension = p.dimension;
    f.box = p.box;
    f.time = p.time;
    f.x = p.coordinates.data();
    f.v = p.velocities.data();
    f.m = p.masses.data();
    f.u = p.internal_energy.data();
    f.ids = p.ids.data();
    f.n = p.size();
    if (p.smoothing_length.size() != p.size())
        throw std::runtime_error(source + ": no SmoothingLength for the KHI diagnostics");
    f.H = p.smoothing_length.data();
    const Dataset* rho = findDataset(p, "Density");
    const Dataset* P = findDataset(p, "Pressure");
    if (!rho || !P)
        throw std::runtime_error(source + ": the KHI diagnostics need Density and Pressure");
    f.rho = rho->data.data();
    f.P = P->data.data();
    const Dataset* dt_nu = findDataset(p, "ViscousDiffusionTimeStep");
    const Dataset* dt = findDataset(p, "TimeStepLimit");
    if (dt_nu && dt) {
        f.dt_nu = dt_nu->data.data();
        f.dt = dt->data.data();
    }
    return f;
}

bool KhiReference::inner(std::int64_t id) const {
    return std::binary_search(inner_ids.begin(), inner_ids.end(), id);
}

KhiReference referenceOf(const KhiFrame& f, const KhiOptions& params) {
    KhiReference ref;
    ref.wavelength = params.wavelength > 0.0 ? params.wavelength : 0.5 * f.box[0];
    ref.interface = params.interface > 0.0 ? params.interface : 0.25 * f.box[1];
    double rho_sum[2] = {0.0, 0.0}, v_sum[2] = {0.0, 0.0}, count[2] = {0.0, 0.0};
    ref.rho_min = f.n ? f.rho[0] : 0.0;
    ref.rho_max = ref.rho_min;
    for (std::size_t k = 0; k < f.n; ++k) {
        const int layer = std::abs(yPrime(f, k)) < ref.interface ? 0 : 1;
        if (layer == 0)
            ref.inner_ids.push_back(f.ids[k]);
        rho_sum[layer] += f.rho[k];
        v_sum[layer] += f.v[3 * k];
        count[layer] += 1.0;
        ref.rho_min = std::min(ref.rho_min, f.rho[k]);
        ref.rho_max = std::max(ref.rho_max, f.rho[k]);
    }
    std::sort(ref.inner_ids.begin(), ref.inner_ids.end());
    ref.rho_inner = count[0] > 0.0 ? rho_sum[0] / count[0] : 0.0;
    ref.rho_outer = count[1] > 0.0 ? rho_sum[1] / count[1] : 0.0;
    ref.v_inner = count[0] > 0.0 ? v_sum[0] / count[0] : 0.0;
    ref.v_outer = count[1] > 0.0 ? v_sum[1] / count[1] : 0.0;
    return ref;
}

double billowHeight(const KhiFrame& f, const KhiReference& ref, int bins, double purity) {
    std::vector<double> inner, total;
    binSums(
        f, bins, [&](std::size_t k) { return ref.inner(f.ids[k]) ? 1.0 : 0.0; }, inner, total);
    int top = -1, bottom = -1;
    for (int b = 0; b < bins && top < 0; ++b)
        if (total[b] > 0.0 && total[b] - inner[b] >= purity * total[b])
            top = b;
    for (int b = bins - 1; b >= 0 && bottom < 0; --b)
        if (total[b] > 0.0 && inner[b] >= purity * total[b])
            bottom = b;
    if (top < 0 || bottom < 0)
        return kNaN;
    const double width = 0.5 * f.box[1] / bins;
    return top * width - (bottom + 1) * width;
}

double modeAmplitude(const KhiFrame& f, const KhiReference& ref, bool both_halves) {
    const double k_x = 2.0 * kPi / ref.wavelength;
    double s = 0.0, c = 0.0, d = 0.0;
    for (std::size_t k = 0; k < f.n; ++k) {
        const double y = yPrime(f, k);
        if (!both_halves && y < 0.0)
            continue;
        const double distance =
            y >= 0.0 ? std::abs(y - ref.interface) : std::abs(y + ref.interface);
        const double weight = std::pow(f.H[k], f.dimension) * std::exp(-k_x * distance);
        // Eq. 3.1-3.2 take sin and cos of 2 pi (x + lambda / 2) / lambda.
        const double phase = k_x * (f.x[3 * k] + 0.5 * ref.wavelength);
        s += f.v[3 * k + 1] * weight * std::sin(phase);
        c += f.v[3 * k + 1] * weight * std::cos(phase);
        d += weight;
    }
    if (!(d > 0.0))
        return kNaN;
    return 2.0 * std::sqrt((s / d) * (s / d) + (c / d) * (c / d));
}

KhiEnergies energies(const KhiFrame& f, double gamma) {
    KhiEnergies e;
    double mass = 0.0, volume = 0.0;
    for (std::size_t k = 0; k < f.n; ++k) {
        double v2 = 0.0;
        for (int a = 0; a < 3; ++a)
            v2 += f.v[3 * k + a] * f.v[3 * k + a];
        const double vy = f.v[3 * k + 1];
        mass += f.m[k];
        e.kinetic += 0.5 * f.m[k] * v2;
        e.kinetic_y += 0.5 * f.m[k] * vy * vy;
        e.internal += f.m[k] * f.u[k];
        const double V = f.m[k] / f.rho[k];
        volume += V;
        const double A = f.P[k] / std::pow(f.rho[k], gamma);
        e.entropy += A * V;
        e.log_entropy += f.m[k] * std::log(A);
    }
    if (mass > 0.0) {
        e.kinetic /= mass;
        e.kinetic_y /= mass;
        e.internal /= mass;
        e.log_entropy /= mass;
    }
    e.total = e.kinetic + e.internal;
    e.entropy = volume > 0.0 ? e.entropy / volume : 0.0;
    return e;
}

double interfaceWidth(const KhiFrame& f, const KhiReference& ref, int density_bins, int bins) {
    const double bin_rho = (ref.rho_max - ref.rho_min) / density_bins;
    if (!(bin_rho > 0.0))
        return kNaN;
    const double dense = ref.rho_max - bin_rho, light = ref.rho_min + bin_rho;
    std::vector<double> sum, count;
    binSums(
        f, bins, [&](std::size_t k) { return f.rho[k]; }, sum, count);
    int last_dense = -1, first_light = -1;
    for (int b = 0; b < bins; ++b) {
        if (!(count[b] > 0.0))
            continue;
        const double mean = sum[b] / count[b];
        if (mean >= dense)
            last_dense = b;
        if (mean <= light && first_light < 0)
            first_light = b;
    }
    if (last_dense < 0 || first_light < 0)
        return kNaN;
    const double width = 0.5 * f.box[1] / bins;
    return first_light * width - (last_dense + 1) * width;
}

double mixedFraction(const KhiFrame& f, const KhiReference& ref, double threshold) {
    const double lo = std::min(ref.rho_inner, ref.rho_outer);
    const double hi = std::max(ref.rho_inner, ref.rho_outer);
    const double margin = threshold * (hi - lo);
    if (!(margin > 0.0) || f.n == 0)
        return kNaN;
    std::size_t mixed = 0;
    for (std::size_t k = 0; k < f.n; ++k)
        mixed += (f.rho[k] > lo + margin && f.rho[k] < hi - margin) ? 1 : 0;
    return static_cast<double>(mixed) / static_cast<double>(f.n);
}

void shearProfile(const KhiFrame& f, const KhiReference& ref, int bins, std::vector<double>& y,
                  std::vector<double>& v_x) {
    std::vector<double> sum, count;
    binSums(
        f, bins, [&](std::size_t k) { return f.v[3 * k]; }, sum, count);
    y.clear();
    v_x.clear();
    const double width = 0.5 * f.box[1] / bins;
    for (int b = 0; b < bins; ++b)
        if (count[b] > 0.0) {
            y.push_back((b + 0.5) * width - ref.interface);
            v_x.push_back(sum[b] / count[b]);
        }
}

double diffusionBoundFraction(const KhiFrame& f) {
    if (!f.dt_nu || !f.dt || f.n == 0)
        return kNaN;
    std::size_t bound = 0;
    for (std::size_t k = 0; k < f.n; ++k)
        bound += f.dt_nu[k] <= f.dt[k] ? 1 : 0;
    return static_cast<double>(bound) / static_cast<double>(f.n);
}

double fittedSlope(const std::vector<double>& t, const std::vector<double>& y, double from,
                   double to) {
    double n = 0.0, st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] < from || t[k] > to || !std::isfinite(y[k]))
            continue;
        n += 1.0;
        st += t[k];
        sy += y[k];
        stt += t[k] * t[k];
        sty += t[k] * y[k];
    }
    const double det = n * stt - st * st;
    if (n < 2.0 || !(det > 0.0))
        return kNaN;
    return (n * sty - st * sy) / det;
}

} // namespace billow::analysis
