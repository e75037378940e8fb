//! \brief A NaN in the particle state stops the run with a message naming the particle id, the
//! field, the step and the time, and leaves a diagnostic snapshot; never a silent NaN.
#include "app/RunOptions.hpp"
#include "app/Simulation.hpp"
#include "core/BadStateError.hpp"
#include "hydro/SchemeRegistry.hpp"
#include "io/Deck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using namespace billow;

TEST(BadState, NanStopsTheRunNamingParticleFieldStepAndTime) {
    namespace fs = std::filesystem;
    const std::string dir = (fs::current_path() / "bad_state").string();
    fs::remove_all(dir);
    io::Deck deck = io::Deck::fromString("scene: {dimension: 1, box: [1.0], gamma: 1.4,\n"
                                         "        initial_conditions: {file: unused.hdf5}}\n"
                                         "hydro: {kernel: cubic_spline, neighbours: 5}\n"
                                         "conductivity: {mode: off}\n"
                                         "time: {end: 0.1}\n"
                                         "output: {directory: '" +
                                             dir + "', progress: never}\n",
                                         "<bad state deck>");
    const RunOptions config = readRunOptions(deck);
    // 64 particles of a uniform gas; particle id 17 carries a NaN velocity.
    ParticleData ics;
    ics.dimension = 1;
    ics.box = {1.0};
    const int n = 64;
    for (int k = 0; k < n; ++k) {
        ics.coordinates.insert(ics.coordinates.end(), {(k + 0.5) / n, 0.0, 0.0});
        ics.velocities.insert(ics.velocities.end(), {k == 16 ? std::nan("") : 0.0, 0.0, 0.0});
        ics.masses.push_back(1.0 / n);
        ics.internal_energy.push_back(1.0);
        ics.ids.push_back(k + 1);
    }
    const RegistryEntry* entry = findScheme(variantOf(config), "cubic_spline", 1);
    ASSERT_TRUE(entry) << "this build lacks SPH with the cubic spline in 1D";
    auto sim = std::make_unique<Simulation>(
        config, deck, makeStepper(entry->make(schemeParamsOf(config)), config, ics, deck.name()));
    try {
        sim->run();
        FAIL() << "a NaN velocity must stop the run";
    } catch (const BadStateError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("particle id "), std::string::npos) << what;
        EXPECT_NE(what.find("step 0"), std::string::npos) << what;
        EXPECT_NE(what.find("t = "), std::string::npos) << what;
        // Caught in the first force evaluation, at id 17 or a neighbour its NaN reached.
        EXPECT_NE(what.find(" has a bad "), std::string::npos) << what;
    }
    EXPECT_TRUE(fs::exists(dir + "/snapshot_failure.hdf5"));
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().extension().string().find("tmp"), std::string::npos) << entry.path();
}

} // namespace
