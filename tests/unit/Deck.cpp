//! \brief Deck reading: defaults, overrides, and errors that name file, line, key and expectation.
#include "app/RunOptions.hpp"

#include <gtest/gtest.h>

namespace {

using namespace billow;
using billow::io::Deck;

constexpr const char* kGood = R"(scene:
  dimension: 2
  box: [4.0, 2.0]
  initial_conditions: {generator: lattice, spacing: 0.5}
hydro:
  kernel: cubic_spline
  neighbours: 32
time:
  end: 1.0
)";

std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        Deck deck = Deck::fromString(text, "test.yaml");
        for (const auto& o : overrides)
            deck.applyOverride(o);
        readRunOptions(deck);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Deck, ReadsValuesAndDefaults) {
    Deck deck = Deck::fromString(kGood, "test.yaml");
    const auto c = readRunOptions(deck);
    EXPECT_EQ(c.scene.dimension, 2);
    EXPECT_EQ(c.scene.box, (std::vector<double>{4.0, 2.0}));
    EXPECT_EQ(c.hydro.kernel, "cubic_spline");
    EXPECT_EQ(c.hydro.neighbours, 32.0);
    EXPECT_DOUBLE_EQ(c.time.steps.courant, 0.15); // default
    EXPECT_EQ(c.output.directory, "out");         // default
    // Defaults are recorded in the resolved deck too.
    EXPECT_EQ(deck.resolved()["time"]["courant"].as<double>(), 0.15);
    EXPECT_EQ(deck.resolved()["hydro"]["kernel"].as<std::string>(), "cubic_spline");
}

TEST(Deck, OverridesReplaceAndAddKeys) {
    Deck deck = Deck::fromString(kGood, "test.yaml");
    deck.applyOverride("hydro.neighbours=64");
    deck.applyOverride("output.directory=elsewhere");
    const auto c = readRunOptions(deck);
    EXPECT_EQ(c.hydro.neighbours, 64.0);
    EXPECT_EQ(c.output.directory, "elsewhere");
}

TEST(Deck, ChoicesReadAsEnumeratorsAndRecordTheirNames) {
    Deck deck = Deck::fromString(kGood, "test.yaml");
    deck.applyOverride("hydro.neighbour_list=cells");
    deck.applyOverride("viscosity.mode=constant");
    const auto c = readRunOptions(deck);
    EXPECT_EQ(c.hydro.neighbour_list, NeighborStorage::Cells);
    EXPECT_EQ(c.viscosity.mode, kernels::ViscositySwitch::Constant);
    EXPECT_EQ(c.time.step_mode, StepMode::Block); // default
    EXPECT_EQ(deck.resolved()["hydro"]["neighbour_list"].as<std::string>(), "cells");
    EXPECT_EQ(deck.resolved()["time"]["step_mode"].as<std::string>(), "block");
    EXPECT_NE(errorOf(kGood, {"time.step_mode=lazy"}).find("one of block | global, got 'lazy'"),
              std::string::npos)
        << errorOf(kGood, {"time.step_mode=lazy"});
}

TEST(Deck, UnknownKeyNamesFileLineAndKey) {
    const std::string e = errorOf(std::string(kGood) + "output:\n  snapshot_evry: 1\n");
    EXPECT_NE(e.find("test.yaml:11:"), std::string::npos) << e;
    EXPECT_NE(e.find("output.snapshot_evry"), std::string::npos) << e;
    EXPECT_NE(e.find("snapshot_every"), std::string::npos) << e; // lists what is allowed
}

TEST(Deck, WrongTypeNamesKeyAndExpectedType) {
    const std::string e = errorOf(kGood, {"hydro.neighbours=many"});
    EXPECT_NE(e.find("hydro.neighbours"), std::string::npos) << e;
    EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(Deck, OutOfRangeValuesAreRejected) {
    EXPECT_NE(errorOf(kGood, {"time.courant=1.5"}).find("time.courant"), std::string::npos);
    EXPECT_NE(errorOf(kGood, {"scene.dimension=4"}).find("1, 2 or 3"), std::string::npos);
    EXPECT_NE(errorOf(kGood, {"scene.gamma=1.0"}).find("scene.gamma"), std::string::npos);
    EXPECT_NE(errorOf(kGood, {"scene.box=[1.0]"}).find("one length per dimension"),
              std::string::npos);
    EXPECT_NE(errorOf(kGood, {"hydro.kernel=gauss"}).find("wendland_c6"), std::string::npos);
    EXPECT_NE(errorOf(kGood, {"time.end=nan"}).find("time.end"), std::string::npos);
}

TEST(Deck, StructuralErrors) {
    EXPECT_NE(errorOf("hydro: {}\n").find("missing required section 'scene'"), std::string::npos);
    EXPECT_NE(errorOf(std::string(kGood) + "physics: {}\n").find("unknown section 'physics'"),
              std::string::npos);
    EXPECT_NE(errorOf("scene: [1, 2\n").find("not valid YAML"), std::string::npos);
    EXPECT_NE(errorOf(kGood, {"nodot=1"}).find("section.key=value"), std::string::npos);
    const std::string both = errorOf(kGood, {"scene.initial_conditions.file=x.hdf5"});
    EXPECT_NE(both.find("exactly one of"), std::string::npos) << both;
}

TEST(Deck, DuplicateAndNonScalarKeysAreRejected) {
    const std::string dup = errorOf(std::string(kGood) + "output: {directory: a, directory: b}\n");
    EXPECT_NE(dup.find("output.directory' appears twice"), std::string::npos) << dup;
    const std::string seq = errorOf(std::string(kGood) + "output: {[a, b]: 1}\n");
    EXPECT_NE(seq.find("must be plain names"), std::string::npos) << seq;
}

TEST(Deck, OverrideErrorsNameTheOption) {
    const std::string e = errorOf(kGood, {"time.courant=-1"});
    EXPECT_NE(e.find("--set time.courant"), std::string::npos) << e;
}

TEST(Deck, MissingFileIsAnInputError) {
    EXPECT_THROW(Deck::fromFile("/nonexistent/deck.yaml"), InputError);
}

} // namespace
