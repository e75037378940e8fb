//! \brief Parallel HDF5 on 1-4 ranks: a snapshot written collectively from particles scattered
//! over the ranks holds every particle once, in ID order, with its own values; a parallel read
//! gives each rank its share of the rows; rows fetched by ID come from whichever rank read
//! them; a duplicate ID or a bad value on one rank fails every rank.
#include "comm/GatherParticles.hpp"
#include "core/InputError.hpp"
#include "io/InitialConditions.hpp"
#include "io/Restart.hpp"
#include "io/Snapshot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using namespace billow;

constexpr std::size_t kParticles = 1000;

// Sparse IDs, so that the file order is not the ID itself.
std::int64_t idOf(std::size_t k) {
    return 3 + 7 * static_cast<std::int64_t>(k);
}
// A value per particle and column that only its ID decides (the reference for every check).
double valueOf(std::int64_t id, int column) {
    return std::sin(0.37 * id + column) + 2.0;
}

// The particles that rank r of R holds: every R-th of a scrambled order, in reverse, so that
// no rank holds a contiguous ID range.
ParticleData scattered(const Communicator& comm, std::size_t count = kParticles) {
    ParticleData p;
    p.dimension = 3;
    p.box = {1.0, 1.0, 1.0};
    p.time = 0.25;
    p.extra.push_back({"Density", 1, {}});
    for (std::size_t j = count; j-- > 0;) {
        const std::size_t k = (j * 389) % count; // 389 is prime to 1000 (and 3): a permutation
        if (static_cast<int>(k * 7 % comm.size()) != comm.rank())
            continue;
        const std::int64_t id = idOf(k);
        for (int d = 0; d < 3; ++d) {
            p.coordinates.push_back(valueOf(id, d) / 3.0);
            p.velocities.push_back(valueOf(id, 3 + d));
        }
        p.masses.push_back(valueOf(id, 6));
        p.internal_energy.push_back(valueOf(id, 7));
        p.smoothing_length.push_back(valueOf(id, 8) / 10.0);
        p.ids.push_back(id);
        p.extra[0].data.push_back(valueOf(id, 9));
    }
    return p;
}

// Whether row k of `p` holds the values of particle `id`. The tests count wrong rows instead
// of stopping at the first: a rank leaving a test early would leave the others waiting in
// the next collective call.
bool holds(const ParticleData& p, std::size_t k, std::int64_t id) {
    bool ok = p.ids[k] == id;
    for (int d = 0; d < 3; ++d) {
        ok = ok && p.coordinates[3 * k + d] == valueOf(id, d) / 3.0;
        ok = ok && p.velocities[3 * k + d] == valueOf(id, 3 + d);
    }
    ok = ok && p.masses[k] == valueOf(id, 6) && p.internal_energy[k] == valueOf(id, 7) &&
         p.smoothing_length[k] == valueOf(id, 8) / 10.0;
    for (const auto& e : p.extra)
        if (e.name == "Density")
            ok = ok && e.data[k] == valueOf(id, 9);
    return ok;
}

// Rows of `p` that do not hold particle first_row + k of the whole ID order.
std::size_t wrongRows(const ParticleData& p, std::size_t first_row) {
    std::size_t wrong = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
        wrong += holds(p, k, idOf(first_row + k)) ? 0 : 1;
    return wrong;
}

std::string fileName(const std::string& stem) {
    return stem + "_" + std::to_string(Communicator::world().size()) + "ranks.hdf5";
}

void barrier() {
    Communicator::world().min(0.0);
}

// Runs `check` on rank 0 alone, then waits for it on every rank. An exception is a failure,
// not an exit from the test, which would leave the other ranks waiting.
template <class Check>
void onRootThenWait(Check&& check) {
    if (Communicator::world().root()) {
        try {
            check();
        } catch (const std::exception& e) {
            ADD_FAILURE() << e.what();
        }
    }
    barrier();
}

// Writes the scattered particles collectively as `path`, with a restart group. An earlier
// run's file is removed first, so that only this write can pass the checks.
void writeScattered(const std::string& path, std::size_t count = kParticles) {
    const Communicator& comm = Communicator::world();
    if (comm.root())
        std::filesystem::remove(path);
    barrier();
    io::SnapshotMeta meta;
    meta.deck_yaml = "scene: {}";
    meta.restart = {{"FormatVersion", "1"}};
    meta.restart_diagnostics = "time,step\n0,0\n";
    io::writeSnapshot(path, orderById(scattered(comm, count), comm), meta, comm);
}

TEST(ParallelFiles, OrderByIdGivesEachRankAContiguousSortedBlock) {
    const Communicator& comm = Communicator::world();
    const ParticleData block = orderById(scattered(comm), comm);
    EXPECT_EQ(block.total, kParticles);
    EXPECT_EQ(comm.sum(static_cast<long long>(block.size())), static_cast<long long>(kParticles));
    // The blocks, in rank order, are rows [offset, offset + size) of the whole ID order.
    EXPECT_EQ(wrongRows(block, block.offset), 0u);
}

TEST(ParallelFiles, CollectiveSnapshotHoldsEveryParticleOnceInIdOrder) {
    const std::string path = fileName("collective");
    writeScattered(path);
    // The file exists on every rank on return, and no temporary is left.
    EXPECT_TRUE(std::filesystem::exists(path));
    for (const auto& entry : std::filesystem::directory_iterator("."))
        EXPECT_EQ(entry.path().filename().string().find(path + ".tmp"), std::string::npos);
    onRootThenWait([&] {
        const ParticleData all = io::readSnapshot(path, 3, {"Density"});
        EXPECT_EQ(all.size(), kParticles);
        EXPECT_EQ(all.time, 0.25);
        EXPECT_EQ(wrongRows(all, 0), 0u);
        EXPECT_EQ(io::readRestartState(path).diagnostics, "time,step\n0,0\n");
    });
}

TEST(ParallelFiles, ParallelReadGivesEachRankItsShareOfTheRows) {
    const Communicator& comm = Communicator::world();
    const std::string path = fileName("share");
    writeScattered(path);
    const ParticleData share = io::readSnapshot(path, 3, {"Density"}, comm);
    const std::size_t r = comm.rank(), R = comm.size();
    EXPECT_EQ(share.offset, kParticles * r / R);
    EXPECT_EQ(share.size(), kParticles * (r + 1) / R - kParticles * r / R);
    EXPECT_EQ(share.globalSize(), kParticles);
    EXPECT_EQ(wrongRows(share, share.offset), 0u);
}

TEST(ParallelFiles, FetchByIdAnswersFromTheRankThatReadTheRow) {
    const Communicator& comm = Communicator::world();
    const std::string path = fileName("fetch");
    writeScattered(path);
    const ParticleData share = io::readSnapshot(path, 3, {}, comm);
    // Ask for the particles this rank holds in the scattered layout: most were read elsewhere.
    const ParticleData mine = scattered(comm);
    const std::vector<double> x = fetchById(mine.ids, share.ids, share.coordinates, 3, comm);
    std::size_t wrong = x.size() == 3 * mine.size() ? 0 : 1;
    for (std::size_t k = 0; k < mine.size() && wrong == 0; ++k)
        for (int d = 0; d < 3; ++d)
            wrong += x[3 * k + d] == valueOf(mine.ids[k], d) / 3.0 ? 0 : 1;
    EXPECT_EQ(wrong, 0u);
    // An ID no rank holds fails every rank.
    std::vector<std::int64_t> stray{comm.root() ? 1 : idOf(0)};
    EXPECT_THROW(fetchById(stray, share.ids, share.coordinates, 3, comm), std::runtime_error);
}

// Three particles on up to four ranks: ranks with no rows still join every collective write,
// read and fetch.
TEST(ParallelFiles, RanksWithoutParticlesJoinWritesReadsAndFetches) {
    const Communicator& comm = Communicator::world();
    const std::size_t few = 3;
    const std::string path = fileName("few");
    writeScattered(path, few);
    const ParticleData share = io::readSnapshot(path, 3, {"Density"}, comm);
    EXPECT_EQ(share.globalSize(), few);
    EXPECT_EQ(share.size(),
              few * (comm.rank() + 1) / comm.size() - few * comm.rank() / comm.size());
    EXPECT_EQ(wrongRows(share, share.offset), 0u);
    const ParticleData mine = scattered(comm, few);
    const std::vector<double> m = fetchById(mine.ids, share.ids, share.masses, 1, comm);
    std::size_t wrong = m.size() == mine.size() ? 0 : 1;
    for (std::size_t k = 0; k < mine.size() && wrong == 0; ++k)
        wrong += m[k] == valueOf(mine.ids[k], 6) ? 0 : 1;
    EXPECT_EQ(wrong, 0u);
    onRootThenWait([&] { EXPECT_EQ(wrongRows(io::readSnapshot(path, 3, {"Density"}), 0), 0u); });
}

TEST(ParallelFiles, DuplicateIdOnAnotherRankIsFoundOnEveryRank) {
    const Communicator& comm = Communicator::world();
    ParticleData p = scattered(comm);
    EXPECT_FALSE(duplicateId(p.ids, comm).has_value());
    // Rank 0 takes an ID the last rank holds (its own last ID on one rank).
    const auto last_first = comm.allGather(p.ids.empty() ? -1 : p.ids.front());
    if (comm.root())
        p.ids.push_back(last_first[comm.size() - 1]);
    const auto dup = duplicateId(p.ids, comm);
    EXPECT_EQ(dup.value_or(-1), last_first[comm.size() - 1]);
}

TEST(ParallelFiles, BadValueInOneShareFailsEveryRankWithTheMessageOnRankZero) {
    const Communicator& comm = Communicator::world();
    const std::string path = fileName("bad");
    onRootThenWait([&] {
        ParticleData all = orderById(scattered(Communicator::self()), Communicator::self());
        all.masses[kParticles - 1] = std::nan(""); // the file's last row: the last rank's share
        io::writeSnapshot(path, all, {});
    });
    std::string message = "no error";
    try {
        io::readInitialConditions(path, 3, comm);
    } catch (const InputError& e) {
        message = e.what();
    }
    EXPECT_NE(message, "no error");
    // Rank 0, which prints, has the failing rank's message: the file and the row.
    if (comm.root()) {
        EXPECT_EQ(message.find(path + ": Masses of particle " + std::to_string(kParticles - 1)), 0u)
            << message;
    }
}

} // namespace
