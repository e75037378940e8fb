//! \brief Reading and range-checking of the deck sections into the options of the rooms that use
//! them: io's SectionReader parses and checks each value, this file says which key fills which
//! member.
#include "app/RunOptions.hpp"

#include "hydro/PhysicalViscosityModel.hpp"
#include "scenes/Generators.hpp"
#include "smoothing/KernelList.hpp"

#include <cmath>

namespace billow {

namespace {

using io::Deck;
using io::SectionReader;

template <class... Defs>
std::vector<std::string> namesOf(kernels::KernelDefList<Defs...>) {
    return {Defs::name...};
}

// Names accepted by hydro.kernel: the kernel list's, in its order.
const std::vector<std::string>& kernelNames() {
    static const std::vector<std::string> names = namesOf(kernels::AllKernelDefs{});
    return names;
}

SceneOptions readScene(Deck& deck) {
    SceneOptions p;
    SectionReader r(deck, "scene", true);
    p.dimension = r.get("dimension", p.dimension);
    if (p.dimension < 1 || p.dimension > 3)
        r.fail("dimension", "1, 2 or 3");
    if (r.has("box")) {
        p.box = r.get("box", p.box);
        if (static_cast<int>(p.box.size()) != p.dimension)
            r.fail("box", "one length per dimension (" + std::to_string(p.dimension) + ")");
        for (double L : p.box)
            if (!(L > 0.0))
                r.fail("box", "positive lengths");
    }
    p.periodic = r.get("periodic", p.periodic);
    p.gamma = r.get("gamma", p.gamma);
    if (!(p.gamma > 1.0))
        r.fail("gamma", "a number > 1");
    SectionReader ic = r.section("initial_conditions", true);
    if (ic.has("file") == ic.has("generator"))
        throw InputError(deck.name() + ": scene.initial_conditions needs exactly one of "
                                       "'file' or 'generator'");
    if (ic.has("file")) {
        p.ic_file = ic.get<std::string>("file", "");
        if (p.ic_file.empty())
            ic.fail("file", "the path of an HDF5 initial-conditions file");
        ic.finish();
    } else {
        p.generator = ic.choice("generator", "", scenes::generatorNames());
    }
    r.finish();
    if (p.box.empty() && p.ic_file.empty())
        r.fail("box", "box lengths (required unless the IC file provides BoxSize)");
    return p;
}

HydroOptions readHydro(Deck& deck) {
    HydroOptions p;
    SectionReader r(deck, "hydro");
    p.scheme = r.choice("scheme", p.scheme,
                        {{schemeName(SchemeKind::Sph), SchemeKind::Sph},
                         {schemeName(SchemeKind::Mfm), SchemeKind::Mfm}});
    p.kernel = r.choice("kernel", p.kernel, kernelNames());
    p.neighbours = r.get("neighbours", p.neighbours);
    if (!(p.neighbours >= 2.0 && p.neighbours <= 10000.0))
        r.fail("neighbours", "a number in [2, 10000]");
    p.search_skin = r.get("search_skin", p.search_skin);
    if (!(p.search_skin >= 0.0 && p.search_skin <= 1.0))
        r.fail("search_skin", "a number in [0, 1]");
    p.neighbour_list = r.choice("neighbour_list", p.neighbour_list,
                                {{"indices", NeighborStorage::Indices},
                                 {"bits", NeighborStorage::Bits},
                                 {"cells", NeighborStorage::Cells}});
    p.formulation = r.choice(
        "formulation", p.formulation,
        {{"entropy", kernels::Formulation::Entropy}, {"energy", kernels::Formulation::Energy}});
    p.h_tolerance = r.get("h_tolerance", p.h_tolerance);
    if (!(p.h_tolerance > 0.0 && p.h_tolerance < 0.1))
        r.fail("h_tolerance", "a relative tolerance in (0, 0.1)");
    p.h_max_iterations = r.get("h_max_iterations", p.h_max_iterations);
    if (p.h_max_iterations < 1 || p.h_max_iterations > 1000)
        r.fail("h_max_iterations", "an integer in [1, 1000]");
    r.finish();
    return p;
}

// The alpha, alpha_min and alpha_max keys of a dissipation switch, each in [0, 10].
void readAlphas(SectionReader& r, const std::string& section, double& alpha, double& alpha_min,
                double& alpha_max) {
    alpha = r.get("alpha", alpha);
    if (!(alpha >= 0.0 && alpha <= 10.0))
        r.fail("alpha", "a number in [0, 10]");
    alpha_min = r.get("alpha_min", alpha_min);
    alpha_max = r.get("alpha_max", alpha_max);
    if (!(alpha_min >= 0.0 && alpha_min <= alpha_max))
        r.fail("alpha_min", "a number in [0, " + section + ".alpha_max]");
    if (!(alpha_max <= 10.0))
        r.fail("alpha_max", "a number <= 10");
}

kernels::ArtificialViscosityOptions readViscosity(Deck& deck) {
    kernels::ArtificialViscosityOptions p;
    SectionReader r(deck, "viscosity");
    p.mode = r.choice("mode", p.mode,
                      {{"constant", kernels::ViscositySwitch::Constant},
                       {"cullen_dehnen", kernels::ViscositySwitch::CullenDehnen}});
    readAlphas(r, "viscosity", p.alpha, p.alpha_min, p.alpha_max);
    p.beta = r.get("beta", p.beta);
    if (!(p.beta >= 0.0 && p.beta <= 10.0))
        r.fail("beta", "a number in [0, 10]");
    p.decay_length = r.get("decay_length", p.decay_length);
    if (!(p.decay_length > 0.0))
        r.fail("decay_length", "a positive number");
    p.balsara = r.get("balsara", p.balsara);
    r.finish();
    return p;
}

kernels::ArtificialConductivityOptions readConductivity(Deck& deck) {
    kernels::ArtificialConductivityOptions p;
    SectionReader r(deck, "conductivity");
    p.mode = r.choice("mode", p.mode,
                      {{"off", kernels::ConductivityMode::Off},
                       {"constant", kernels::ConductivityMode::Constant},
                       {"time_dependent", kernels::ConductivityMode::TimeDependent}});
    readAlphas(r, "conductivity", p.alpha, p.alpha_min, p.alpha_max);
    r.finish();
    return p;
}

kernels::MfmOptions readMfm(Deck& deck) {
    kernels::MfmOptions p;
    SectionReader r(deck, "mfm");
    p.limiter = r.choice(
        "limiter", p.limiter,
        {{"springel", kernels::SlopeLimiter::Springel}, {"gizmo", kernels::SlopeLimiter::Gizmo}});
    p.riemann = r.choice(
        "riemann", p.riemann,
        {{"hllc", kernels::RiemannSolverKind::Hllc}, {"exact", kernels::RiemannSolverKind::Exact}});
    p.beta_min = r.get("beta_min", p.beta_min);
    p.beta_max = r.get("beta_max", p.beta_max);
    if (!(p.beta_min > 0.0 && p.beta_min <= p.beta_max))
        r.fail("beta_min", "a number in (0, mfm.beta_max]");
    if (!(p.beta_max <= 10.0))
        r.fail("beta_max", "a number <= 10");
    p.condition_critical = r.get("condition_critical", p.condition_critical);
    if (!(p.condition_critical >= 1.0))
        r.fail("condition_critical", "a number >= 1");
    p.condition_danger = r.get("condition_danger", p.condition_danger);
    if (!(p.condition_danger >= p.condition_critical))
        r.fail("condition_danger", "a number >= mfm.condition_critical");
    r.finish();
    return p;
}

Units readUnits(Deck& deck) {
    Units p;
    SectionReader r(deck, "units");
    auto positive = [&](const char* key, double& value) {
        value = r.get(key, value);
        if (!(value > 0.0))
            r.fail(key, "a positive number");
    };
    positive("mass_in_g", p.mass_in_g);
    positive("length_in_cm", p.length_in_cm);
    positive("velocity_in_cm_per_s", p.velocity_in_cm_per_s);
    positive("mean_molecular_weight", p.mean_molecular_weight);
    r.finish();
    return p;
}

kernels::PhysicalViscosityOptions readPhysicalViscosity(Deck& deck) {
    using Mode = kernels::PhysicalViscosityMode;
    kernels::PhysicalViscosityOptions p;
    SectionReader r(deck, "physical_viscosity");
    p.mode = r.choice(
        "mode", p.mode,
        {{"off", Mode::Off}, {"braginskii", Mode::Braginskii}, {"constant", Mode::Constant}});
    if (p.mode == Mode::Braginskii) {
        p.shear_fraction = r.get("shear_fraction", p.shear_fraction);
        if (!(p.shear_fraction >= 0.0))
            r.fail("shear_fraction", "a fraction of the Braginskii viscosity >= 0");
        p.temperature = r.get("temperature", p.temperature);
        if (!(p.temperature >= 0.0))
            r.fail("temperature", "a temperature in K >= 0 (0: from each particle)");
        p.coulomb_logarithm = r.get("coulomb_logarithm", p.coulomb_logarithm);
        if (!(p.coulomb_logarithm > 0.0))
            r.fail("coulomb_logarithm", "a positive number");
    } else if (p.mode == Mode::Constant) {
        p.shear_viscosity = r.require<double>("shear_viscosity");
        if (!(p.shear_viscosity >= 0.0))
            r.fail("shear_viscosity", "a dynamic viscosity eta >= 0 in internal units");
    }
    if (p.mode != Mode::Off) {
        p.bulk_ratio = r.get("bulk_ratio", p.bulk_ratio);
        if (!(p.bulk_ratio >= 0.0))
            r.fail("bulk_ratio", "a ratio zeta / eta >= 0");
        p.diffusion_courant = r.get("diffusion_courant", p.diffusion_courant);
        if (!(p.diffusion_courant > 0.0 && p.diffusion_courant <= 1.0))
            r.fail("diffusion_courant", "a number in (0, 1]");
    }
    r.finish();
    return p;
}

analysis::KhiOptions readAnalysis(Deck& deck) {
    analysis::KhiOptions p;
    SectionReader r(deck, "analysis");
    p.khi = r.get("khi", p.khi);
    p.wavelength = r.get("wavelength", p.wavelength);
    if (!(p.wavelength >= 0.0))
        r.fail("wavelength", "a wavelength >= 0 (0: half the box along x)");
    p.interface = r.get("interface", p.interface);
    if (!(p.interface >= 0.0))
        r.fail("interface", "a height >= 0 above the box centre (0: a quarter of L_y)");
    p.mode_sum =
        r.choice("mode_sum", p.mode_sum,
                 {{"thesis", analysis::ModeSum::Thesis}, {"mcnally", analysis::ModeSum::McNally}});
    auto bins = [&](const char* key, int& value) {
        value = r.get(key, value);
        if (value < 2 || value > 100000)
            r.fail(key, "a bin count in [2, 100000]");
    };
    bins("height_bins", p.height_bins);
    bins("width_density_bins", p.width_density_bins);
    bins("width_bins", p.width_bins);
    bins("erf_bins", p.erf_bins);
    p.purity = r.get("purity", p.purity);
    if (!(p.purity > 0.5 && p.purity <= 1.0))
        r.fail("purity", "a fraction in (0.5, 1]");
    p.mixed_threshold = r.get("mixed_threshold", p.mixed_threshold);
    if (!(p.mixed_threshold > 0.0 && p.mixed_threshold < 0.5))
        r.fail("mixed_threshold", "a fraction in (0, 0.5)");
    p.erf_until = r.get("erf_until", p.erf_until);
    p.growth_from = r.get("growth_from", p.growth_from);
    p.growth_to = r.get("growth_to", p.growth_to);
    if (p.growth_to != 0.0 && !(p.growth_to > p.growth_from))
        r.fail("growth_to", "a time after analysis.growth_from (or 0: the last snapshot)");
    r.finish();
    return p;
}

TimeOptions readTime(Deck& deck) {
    TimeOptions p;
    SectionReader r(deck, "time");
    p.begin_given = r.has("begin");
    p.begin = r.get("begin", p.begin);
    p.end = r.get("end", p.end);
    if (p.end < p.begin)
        r.fail("end", "a time >= time.begin (" + std::to_string(p.begin) + ")");
    p.steps.courant = r.get("courant", p.steps.courant);
    if (!(p.steps.courant > 0.0 && p.steps.courant <= 1.0))
        r.fail("courant", "a number in (0, 1]");
    p.max_steps = r.get("max_steps", p.max_steps);
    if (p.max_steps < 0)
        r.fail("max_steps", "an integer >= 0");
    p.step_mode = r.choice("step_mode", p.step_mode,
                           {{"block", StepMode::Block}, {"global", StepMode::Global}});
    p.max_dt = r.get("max_dt", p.max_dt);
    if (!(p.max_dt >= 0.0))
        r.fail("max_dt", "a time >= 0 (0: the output interval)");
    p.steps.acceleration_eta = r.get("acceleration_eta", p.steps.acceleration_eta);
    if (!(p.steps.acceleration_eta > 0.0))
        r.fail("acceleration_eta", "a positive number");
    p.wake_up = r.get("wake_up", p.wake_up);
    p.wake_up_factor = r.get("wake_up_factor", p.wake_up_factor);
    if (!(p.wake_up_factor >= 1.0))
        r.fail("wake_up_factor", "a number >= 1");
    p.steps.neighbour_step_ratio = r.get("neighbour_step_ratio", p.steps.neighbour_step_ratio);
    if (!(p.steps.neighbour_step_ratio >= 1.0))
        r.fail("neighbour_step_ratio", "a number >= 1");
    r.finish();
    return p;
}

OutputOptions readOutput(Deck& deck) {
    OutputOptions p;
    SectionReader r(deck, "output");
    p.directory = r.get("directory", p.directory);
    if (p.directory.empty())
        r.fail("directory", "a non-empty path");
    p.snapshot_every = r.get("snapshot_every", p.snapshot_every);
    if (!(p.snapshot_every >= 0.0))
        r.fail("snapshot_every", "a time >= 0");
    p.diagnostics_every = r.get("diagnostics_every", p.diagnostics_every);
    if (p.diagnostics_every < 1)
        r.fail("diagnostics_every", "an integer >= 1");
    p.progress = r.choice("progress", p.progress,
                          {{"auto", io::ProgressMode::Auto},
                           {"always", io::ProgressMode::Always},
                           {"never", io::ProgressMode::Never}});
    p.checkpoint_every = r.get("checkpoint_every", p.checkpoint_every);
    if (!(p.checkpoint_every >= 0.0))
        r.fail("checkpoint_every", "wall-clock seconds >= 0 (0: no periodic restart files)");
    r.finish();
    return p;
}

ParallelOptions readParallel(Deck& deck) {
    ParallelOptions p;
    SectionReader r(deck, "parallel");
    p.imbalance = r.get("imbalance", p.imbalance);
    if (!(p.imbalance >= 1.0))
        r.fail("imbalance", "a number >= 1 (the heaviest rank's work over the mean)");
    r.finish();
    return p;
}

} // namespace

RunOptions readRunOptions(Deck& deck) {
    static const std::vector<std::string> sections{
        "scene", "hydro",  "viscosity", "conductivity", "mfm", "units", "physical_viscosity",
        "time",  "output", "analysis",  "parallel"};
    for (const auto& entry : deck.root()) {
        if (!entry.first.IsScalar())
            throw InputError(deck.where(entry.first) + "section names must be plain names");
        const std::string name = entry.first.as<std::string>();
        bool known = false;
        for (const auto& s : sections)
            known = known || s == name;
        if (!known)
            throw InputError(deck.where(entry.first) + "unknown section '" + name +
                             "'; allowed: scene | hydro | viscosity | conductivity | mfm | units | "
                             "physical_viscosity | time | output | analysis | parallel");
    }
    RunOptions c;
    c.scene = readScene(deck);
    c.hydro = readHydro(deck);
    c.viscosity = readViscosity(deck);
    c.conductivity = readConductivity(deck);
    c.mfm = readMfm(deck);
    c.units = readUnits(deck);
    c.physical_viscosity = readPhysicalViscosity(deck);
    c.analysis = readAnalysis(deck);
    c.time = readTime(deck);
    c.output = readOutput(deck);
    c.parallel = readParallel(deck);
    return c;
}

SceneOptions readSceneOptions(Deck& deck) {
    return readScene(deck);
}

analysis::KhiOptions readKhiOptions(Deck& deck) {
    return readAnalysis(deck);
}

SchemeVariant variantOf(const RunOptions& c) {
    SchemeVariant v;
    v.scheme = c.hydro.scheme;
    v.conduction =
        c.hydro.scheme == SchemeKind::Sph && c.conductivity.mode != kernels::ConductivityMode::Off;
    v.riemann =
        c.hydro.scheme == SchemeKind::Mfm ? c.mfm.riemann : kernels::RiemannSolverKind::Hllc;
    v.viscosity = c.physical_viscosity.mode != kernels::PhysicalViscosityMode::Off;
    return v;
}

namespace {

kernels::SphParams sphParamsOf(const RunOptions& c) {
    kernels::SphParams p;
    p.eos.gamma = c.scene.gamma;
    p.formulation = c.hydro.formulation;
    p.neighbours = c.hydro.neighbours;
    p.h_tolerance = c.hydro.h_tolerance;
    p.h_max_iterations = c.hydro.h_max_iterations;
    p.artificial_viscosity = c.viscosity;
    p.conductivity = c.conductivity;
    p.steps = c.time.steps;
    p.physical_viscosity = physicalViscosityOf(c.physical_viscosity, c.units, c.scene.gamma);
    return p;
}

kernels::MfmParams mfmParamsOf(const RunOptions& c) {
    kernels::MfmParams p;
    p.eos.gamma = c.scene.gamma;
    p.neighbours = c.hydro.neighbours;
    p.h_tolerance = c.hydro.h_tolerance;
    p.h_max_iterations = c.hydro.h_max_iterations;
    p.mfm = c.mfm;
    p.steps = c.time.steps;
    p.physical_viscosity = physicalViscosityOf(c.physical_viscosity, c.units, c.scene.gamma);
    return p;
}

} // namespace

SchemeParams schemeParamsOf(const RunOptions& c) {
    return {sphParamsOf(c), mfmParamsOf(c)};
}

} // namespace billow
