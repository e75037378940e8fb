//! \brief The billow command line: run, check, info.
#include "app/Analyse.hpp"
#include "app/BuildInfo.hpp"
#include "app/DefaultDeck.hpp"
#include "app/Factory.hpp"
#include "comm/Communicator.hpp"
#include "core/BadStateError.hpp"
#include "core/InputError.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: billow run [DECK] [--set section.key=value ...]   run DECK (default: the embedded\n"
    "                                                        lattice deck)\n"
    "       billow run --restart FILE [--set ...]            continue the run of restart file\n"
    "                                                        FILE (OUTDIR/restart.hdf5)\n"
    "       billow check DECK [--set section.key=value ...] validate DECK and its ICs, print\n"
    "                                                        the resolved deck\n"
    "       billow analyse OUTDIR [--set analysis.key=value] the KHI diagnostics of OUTDIR's\n"
    "                                                        snapshots (khi_*.csv)\n"
    "       billow info                                      version, Kokkos, back ends, HDF5\n"
    "Kokkos options (--kokkos-threads=N, ...) and environment variables pass through.\n";

struct Command {
    std::string verb;
    std::string deck;
    std::string restart;
    std::vector<std::string> overrides;
};

Command parse(int argc, char** argv) {
    Command c;
    if (argc < 2)
        throw billow::InputError(std::string("no command given\n") + kUsage);
    c.verb = argv[1];
    for (int k = 2; k < argc; ++k) {
        const std::string arg = argv[k];
        if (arg == "--set") {
            if (k + 1 >= argc)
                throw billow::InputError("--set needs section.key=value");
            c.overrides.push_back(argv[++k]);
        } else if (arg.rfind("--set=", 0) == 0) {
            c.overrides.push_back(arg.substr(6));
        } else if (arg == "--restart") {
            if (k + 1 >= argc)
                throw billow::InputError("--restart needs a restart file");
            c.restart = argv[++k];
        } else if (!arg.empty() && arg[0] == '-') {
            throw billow::InputError("unknown option '" + arg + "'\n" + kUsage);
        } else if (c.deck.empty()) {
            c.deck = arg;
        } else {
            throw billow::InputError("more than one deck given ('" + c.deck + "' and '" + arg +
                                     "')");
        }
    }
    return c;
}

billow::io::Deck loadDeck(const Command& c) {
    auto deck = c.deck.empty()
                    ? billow::io::Deck::fromString(billow::kDefaultDeck, "<embedded default deck>")
                    : billow::io::Deck::fromFile(c.deck);
    for (const auto& o : c.overrides)
        deck.applyOverride(o);
    return deck;
}

int execute(const Command& c) {
    if (c.verb == "info") {
        for (const auto& [key, value] : billow::buildInfo())
            std::printf("%-15s %s\n", key.c_str(), value.c_str());
        return 0;
    }
    if (!c.restart.empty() && c.verb != "run")
        throw billow::InputError("--restart belongs to billow run");
    if (c.verb == "run" && !c.restart.empty()) {
        if (!c.deck.empty())
            throw billow::InputError("--restart takes its deck from the restart file; drop '" +
                                     c.deck + "' (use --set to change keys)");
        return billow::prepareRestart(c.restart, c.overrides).run();
    }
    if (c.verb == "run") {
        auto deck = loadDeck(c);
        auto prepared = billow::prepareRun(deck);
        return prepared.run();
    }
    if (c.verb == "analyse" || c.verb == "analyze") {
        if (c.deck.empty())
            throw billow::InputError("analyse needs an output directory");
        return billow::analyseRun(c.deck, c.overrides);
    }
    if (c.verb == "check") {
        if (c.deck.empty())
            throw billow::InputError("check needs a DECK");
        auto deck = loadDeck(c);
        auto prepared = billow::prepareRun(deck);
        std::printf("# %s: valid (%s)\n%s", deck.name().c_str(), prepared.describe().c_str(),
                    deck.resolvedText().c_str());
        return 0;
    }
    if (c.verb == "help" || c.verb == "--help" || c.verb == "-h") {
        std::printf("%s", kUsage);
        return 0;
    }
    throw billow::InputError("unknown command '" + c.verb + "'\n" + kUsage);
}

} // namespace

int main(int argc, char** argv) {
    billow::Communicator::initialise(argc, argv);
    Kokkos::initialize(argc, argv);
    const billow::Communicator& comm = billow::Communicator::world();
    int code = 0;
    try {
        code = execute(parse(argc, argv));
    } catch (const billow::InputError& e) {
        // Every rank reads the same deck and fails alike: rank 0 speaks for all.
        if (comm.root())
            std::fprintf(stderr, "billow: error: %s\n", e.what());
        code = 2;
    } catch (const billow::BadStateError& e) {
        // Raised on all ranks together, after the failure snapshot.
        if (comm.root() || std::strstr(e.what(), "another rank") == nullptr)
            std::fprintf(stderr, "billow: failed: %s\n", e.what());
        code = 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "billow: failed%s: %s\n",
                     comm.size() > 1 ? (" on rank " + std::to_string(comm.rank())).c_str() : "",
                     e.what());
        // The other ranks may be waiting in a collective call: stop them too.
        if (comm.size() > 1) {
            std::fflush(stderr);
            comm.abort(1);
        }
        code = 1;
    }
    Kokkos::finalize();
    billow::Communicator::finalise();
    return code;
}
