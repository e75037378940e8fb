//! \brief Deck -> initial conditions -> the compiled scheme -> Simulation.
#include "app/Factory.hpp"

#include "app/Simulation.hpp"

#include "comm/AgreeOnError.hpp"
#include "comm/GatherParticles.hpp"
#include "core/Fields.hpp"
#include "core/InputError.hpp"
#include "core/Types.hpp"
#include "hydro/SchemeRegistry.hpp"
#include "io/InitialConditions.hpp"
#include "io/Restart.hpp"
#include "scenes/Generators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace billow {

namespace {

void reconcileBox(RunOptions& config, ParticleData& ics, const io::Deck& deck) {
    auto& scene = config.scene;
    if (ics.box.empty() && scene.box.empty())
        throw InputError(deck.name() + ": key 'scene.box' is missing and the IC file " +
                         scene.ic_file + " has no /Header BoxSize");
    if (scene.box.empty()) {
        scene.box = ics.box;
    } else if (!ics.box.empty()) {
        for (int d = 0; d < scene.dimension; ++d)
            if (std::abs(ics.box[d] - scene.box[d]) > 1e-9 * scene.box[d]) {
                std::ostringstream msg;
                msg << deck.name() << ": key 'scene.box' has length " << scene.box[d]
                    << " along dimension " << d << " but " << scene.ic_file << " has BoxSize "
                    << ics.box[d] << "; make them agree or drop scene.box";
                throw InputError(msg.str());
            }
    }
    ics.box = scene.box;
}

// This rank's part of the ICs (`ics`), wrapped into a periodic box.
void placeInBox(ParticleData& ics, const SceneOptions& scene, const std::string& source) {
    if (ics.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max() / 4))
        throw InputError(source + ": " + std::to_string(ics.size()) +
                         " particles exceed what one rank indexes (" +
                         std::to_string(std::numeric_limits<Index>::max() / 4) + ")");
    if (!scene.periodic)
        return;
    for (std::size_t k = 0; k < ics.size(); ++k)
        for (int d = 0; d < scene.dimension; ++d) {
            double& x = ics.coordinates[3 * k + d];
            const double L = scene.box[d];
            x -= L * std::floor(x / L);
            if (x >= L)
                x -= L;
        }
}

} // namespace

ParticleData loadInitialConditions(io::Deck& deck, RunOptions& config) {
    const auto& scene = config.scene;
    // Each rank holds its share: read in parallel, or generated whole and sliced.
    const Communicator& comm = Communicator::world();
    ParticleData ics;
    std::string source;
    if (!scene.ic_file.empty()) {
        ics = io::readInitialConditions(scene.ic_file, scene.dimension, comm);
        source = scene.ic_file;
    } else {
        ics = rankShare(scenes::generate(deck, scene, config.units), comm);
        source = deck.name() + " (generator " + scene.generator + ")";
    }
    reconcileBox(config, ics, deck);
    agreeOnInputError(comm, [&] {
        placeInBox(ics, config.scene, source);
        io::validateParticles(ics, source);
    });
    if (const auto dup = duplicateId(ics.ids, comm))
        throw InputError(source + ": ParticleIDs are not unique (" + std::to_string(*dup) +
                         " appears twice)");
    // A run from a snapshot continues at the snapshot's time unless the deck says otherwise.
    auto& time = config.time;
    if (!time.begin_given && !scene.ic_file.empty()) {
        time.begin = ics.time;
        deck.setResolved("time.begin", ics.time);
        if (time.end < time.begin)
            throw InputError(deck.name() + ": key 'time.end' is " + std::to_string(time.end) +
                             ", before the IC file's Time " + std::to_string(ics.time));
    }
    return ics;
}

namespace {

// The compiled Simulation for `c`'s scheme, kernel and dimension, built from `ics`.
std::unique_ptr<Simulation> makeSimulation(const RunOptions& c, const io::Deck& deck,
                                           const ParticleData& ics) {
    // Options that change a pass' pair body select a compiled variant of the scheme.
    const SchemeVariant variant = variantOf(c);
    const RegistryEntry* entry = findScheme(variant, c.hydro.kernel, c.scene.dimension);
    if (!entry)
        throw InputError(
            deck.name() + ": this build of billow has no " + variantName(variant) +
            " scheme with kernel " + c.hydro.kernel + " in " + std::to_string(c.scene.dimension) +
            "D (CMake options BILLOW_KERNELS and BILLOW_DIMENSIONS choose what is built)");
    return std::make_unique<Simulation>(
        c, deck, makeStepper(entry->make(schemeParamsOf(c)), c, ics, deck.name()));
}

} // namespace

PreparedRun::PreparedRun() = default;
PreparedRun::PreparedRun(PreparedRun&&) noexcept = default;
PreparedRun::~PreparedRun() = default;

int PreparedRun::run() {
    return sim->run();
}

std::string PreparedRun::describe() const {
    return sim->describe();
}

PreparedRun prepareRun(io::Deck& deck) {
    PreparedRun run;
    run.config = readRunOptions(deck);
    const ParticleData ics = loadInitialConditions(deck, run.config);
    run.sim = makeSimulation(run.config, deck, ics);
    return run;
}

PreparedRun prepareRestart(const std::string& path, const std::vector<std::string>& overrides) {
    const io::RestartState state = io::readRestartState(path);
    if (state.number(path, "FormatVersion") != 1.0)
        throw InputError(path + ": restart format version " + state.values.at("FormatVersion") +
                         "; this billow reads version 1");
    io::Deck deck = io::Deck::fromString(state.deck_yaml, path + " (its deck)");
    for (const auto& o : overrides)
        deck.applyOverride(o);
    PreparedRun run;
    run.config = readRunOptions(deck);
    std::vector<std::string> fields;
    for (int k = 0; k < kFieldCount; ++k)
        fields.push_back(nameOf(static_cast<Field>(k)));
    fields.push_back("ListPositions");
    fields.push_back("ListSmoothingLength");
    // Each rank reads its share of the rows; restore() sends every particle to its owner.
    const Communicator& comm = Communicator::world();
    const ParticleData share = io::readSnapshot(path, run.config.scene.dimension, fields, comm);
    const auto lasts = comm.allGather(share.ids.empty() ? std::numeric_limits<long long>::min()
                                                        : share.ids.back());
    bool sorted = std::is_sorted(share.ids.begin(), share.ids.end());
    for (int r = 0; r < comm.rank() && !share.ids.empty(); ++r)
        sorted = sorted && lasts[r] < share.ids.front();
    if (comm.min(sorted ? 1.0 : 0.0) < 1.0)
        throw InputError(path + ": ParticleIDs are not sorted; not a restart file billow wrote");
    run.sim = makeSimulation(run.config, deck, share);
    run.sim->restore(share, state, path);
    return run;
}

} // namespace billow
