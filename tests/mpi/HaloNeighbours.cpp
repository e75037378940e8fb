//! \brief Domain decomposition, migration and halo on 1-4 ranks against one rank holding all
//! particles: every particle ends on exactly one rank, every neighbour list row (IDs, in
//! order) equals the single-rank row, and ghosts carry their source's fields and position
//! (shifted by whole box lengths).
#include "hydro/HydroDriver.hpp"
#include "support/RandomParticles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace {

using namespace billow;

// Rows of `p` as host copies, for slicing and lookups.
template <int Dim>
struct HostParticles {
    explicit HostParticles(const ParticleSet<Dim>& p)
        : x(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x)),
          h(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.h)),
          m(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.m)),
          id(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id)) {}
    typename VectorView<Dim>::HostMirror x;
    typename ScalarView<>::HostMirror h, m;
    typename Kokkos::View<ParticleId*, MemSpace>::HostMirror id;
};

// Particles [first, last) of `all` as a new set (this rank's starting share).
template <int Dim>
ParticleSet<Dim> slice(const HostParticles<Dim>& all, Index first, Index last) {
    ParticleSet<Dim> p(last - first);
    auto x = Kokkos::create_mirror_view(p.x);
    auto h = Kokkos::create_mirror_view(p.h);
    auto m = Kokkos::create_mirror_view(p.m);
    auto id = Kokkos::create_mirror_view(p.id);
    for (Index i = first; i < last; ++i) {
        for (int d = 0; d < Dim; ++d)
            x(i - first, d) = all.x(i, d);
        h(i - first) = all.h(i);
        m(i - first) = all.m(i);
        id(i - first) = all.id(i);
    }
    Kokkos::deep_copy(p.x, x);
    Kokkos::deep_copy(p.h, h);
    Kokkos::deep_copy(p.m, m);
    Kokkos::deep_copy(p.id, id);
    return p;
}

// Each row of `driver`'s list as the IDs of its neighbours, in list order, keyed by row ID.
template <int Dim>
std::map<ParticleId, std::vector<ParticleId>> rowsById(const HydroDriver<Dim>& driver) {
    const ListedRows listed = listedRows(driver.neighbors());
    const auto& offsets = listed.offsets;
    const auto& neighbors = listed.neighbors;
    const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), driver.particles().id);
    std::map<ParticleId, std::vector<ParticleId>> rows;
    for (Index i = 0; i < driver.particles().nLocal(); ++i) {
        auto& row = rows[id(i)];
        for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k)
            row.push_back(id(neighbors[k]));
    }
    return rows;
}

// Moves every local by up to `step` per dimension, as a function of its ID alone, so that the
// same particle moves alike on every rank.
template <int Dim>
void driftById(HydroDriver<Dim>& driver, double step) {
    const auto x = driver.particles().x;
    const auto id = driver.particles().id;
    Kokkos::parallel_for(
        "test::drift", driver.particles().nLocal(), KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d)
                x(i, d) += step * (double((id(i) * 7919 + 104729 * d) % 1001) / 500.0 - 1.0);
        });
    Kokkos::fence();
}

// Sets every local's mass to base + 1e-3 ID.
template <int Dim>
void setMassById(HydroDriver<Dim>& driver, double base) {
    const auto m = driver.particles().m;
    const auto id = driver.particles().id;
    Kokkos::parallel_for(
        "test::mass", driver.particles().nLocal(),
        KOKKOS_LAMBDA(const Index i) { m(i) = base + 1e-3 * id(i); });
    Kokkos::fence();
}

template <int Dim>
void checkAgainstOneRank(bool periodic, NeighborCriterion criterion, test::Layout layout,
                         double drift = 0.0) {
    const Communicator& comm = Communicator::world();
    const Index n = 1500;
    const double L = 1.0;
    // Search radii up to 2 h (1 + skin) = 0.26 < L / 2: no particle meets another twice.
    auto full = test::makeParticles<Dim>(n, L, 0.04, 0.12, layout, 7);
    const auto mass = full.m;
    const auto ids = full.id;
    Kokkos::parallel_for(
        "test::mass", n, KOKKOS_LAMBDA(const Index i) { mass(i) = 1.0 + 1e-3 * ids(i); });
    const HostParticles<Dim> all(full);
    Box<Dim> box;
    for (int d = 0; d < Dim; ++d)
        box.length[d] = L;
    box.periodic = periodic;
    const double skin = 0.1;

    HydroDriver<Dim> reference(box, slice(all, 0, n), skin, criterion, Communicator::self());
    reference.rebuildNeighbors();

    const Index first = n * comm.rank() / comm.size(), last = n * (comm.rank() + 1) / comm.size();
    HydroDriver<Dim> driver(box, slice(all, first, last), skin, criterion, comm);
    driver.rebuildNeighbors();
    if (drift > 0.0) {
        // The smoothing-length solver's rebuild: no migration, so locals lie outside their
        // domains by up to `drift` and the halo must widen to still find every pair.
        driftById(reference, drift);
        driftById(driver, drift);
        reference.rebuildNeighbors(false);
        driver.rebuildNeighbors(false);
    }
    driver.updateGhosts(FieldBit::Mass);

    const auto expected = rowsById(reference);

    // Every particle on exactly one rank.
    const auto& p = driver.particles();
    const HostParticles<Dim> mine(p);
    long long id_sum = 0;
    for (Index i = 0; i < p.nLocal(); ++i)
        id_sum += mine.id(i);
    ASSERT_EQ(comm.sum(p.nLocal()), n);
    ASSERT_EQ(comm.sum(id_sum), static_cast<long long>(n) * (n + 1) / 2);

    // Rows: the same neighbours in the same order.
    const auto rows = rowsById(driver);
    for (const auto& [id, row] : rows) {
        const auto it = expected.find(id);
        ASSERT_NE(it, expected.end());
        ASSERT_EQ(row, it->second) << "row of particle " << id << " on rank " << comm.rank();
    }

    // Ghosts: the source's mass and h, at its position plus whole box lengths.
    std::map<ParticleId, Index> index_of;
    for (Index i = 0; i < n; ++i)
        index_of[all.id(i)] = i;
    for (Index g = p.nLocal(); g < p.nTotal(); ++g) {
        const Index s = index_of.at(mine.id(g));
        EXPECT_EQ(mine.m(g), all.m(s));
        EXPECT_EQ(mine.h(g), all.h(s));
        for (int d = 0; d < Dim; ++d) {
            const double shift = (mine.x(g, d) - all.x(s, d)) / L;
            if (drift > 0.0) // the source has moved since `all`: the rows checked the geometry
                continue;
            EXPECT_NEAR(shift, std::round(shift), 1e-12);
            if (!periodic) {
                EXPECT_EQ(shift, 0.0);
            }
        }
    }
}

// A pass over some rows refreshes exactly the ghosts in those rows' lists: each gets its
// source's new value, and (on several ranks) every other ghost keeps its old one, so nothing
// else travelled.
void checkGhostsOfSomeRows(const NeighborStorage storage) {
    const Communicator& comm = Communicator::world();
    const Index n = 1500;
    const auto full = test::makeParticles<3>(n, 1.0, 0.04, 0.12, test::Layout::Random, 11);
    const HostParticles<3> all(full);
    Box<3> box;
    box.length = {1.0, 1.0, 1.0};
    box.periodic = true;
    const Index first = n * comm.rank() / comm.size(), last = n * (comm.rank() + 1) / comm.size();
    HydroDriver<3> driver(box, slice(all, first, last), 0.1, NeighborCriterion::Gather, comm, 1.1,
                          storage);
    driver.rebuildNeighbors();
    setMassById(driver, 1.0);
    driver.updateGhosts(FieldBit::Mass);
    setMassById(driver, 2.0);

    // Every tenth local, like the active few of a block step.
    const Index n_local = driver.particles().nLocal();
    std::vector<Index> chosen;
    for (Index i = 0; i < n_local; i += 10)
        chosen.push_back(i);
    IndexView<> rows("test::rows", chosen.size());
    const auto host_rows = Kokkos::create_mirror_view(rows);
    for (std::size_t k = 0; k < chosen.size(); ++k)
        host_rows(k) = chosen[k];
    Kokkos::deep_copy(rows, host_rows);
    const std::size_t before = driver.ghostRowsReceived();
    driver.updateGhostsFor(FieldBit::Mass, rows);
    const std::size_t received = driver.ghostRowsReceived() - before;

    // The ghosts the rows need, from the decoded list (the decoder itself is checked against
    // a stencil enumeration in tests/unit/NeighborList.cpp): this checks the flagging and the
    // subset exchange.
    std::vector<bool> needed(driver.particles().nGhost(), false);
    const ListedRows listed = listedRows(driver.neighbors());
    for (const Index i : chosen)
        for (std::size_t k = listed.offsets[i]; k < listed.offsets[i + 1]; ++k)
            if (listed.neighbors[k] >= n_local)
                needed[listed.neighbors[k] - n_local] = true;
    const HostParticles<3> mine(driver.particles());
    std::size_t wrong = 0, stale = 0, n_needed = 0;
    for (Index g = 0; g < driver.particles().nGhost(); ++g) {
        const double fresh = 2.0 + 1e-3 * mine.id(n_local + g);
        const double old = 1.0 + 1e-3 * mine.id(n_local + g);
        const double m = mine.m(n_local + g);
        n_needed += needed[g] ? 1 : 0;
        wrong += needed[g] && m != fresh ? 1 : 0;
        stale += !needed[g] && m == old ? 1 : 0;
    }
    EXPECT_EQ(wrong, 0u) << "needed ghosts without their source's value on rank " << comm.rank();
    if (comm.size() > 1) {
        EXPECT_EQ(received, n_needed);
        EXPECT_EQ(stale, driver.particles().nGhost() - n_needed);
        EXPECT_LT(n_needed, static_cast<std::size_t>(driver.particles().nGhost()));
    }
}

TEST(MpiHalo, PassOverSomeRowsExchangesExactlyTheGhostsTheyNeed) {
    checkGhostsOfSomeRows(NeighborStorage::Indices);
}
TEST(MpiHalo, PassOverSomeRowsOfABitListExchangesExactlyTheGhostsTheyNeed) {
    checkGhostsOfSomeRows(NeighborStorage::Bits);
}
TEST(MpiHalo, PassOverSomeRowsOfACellsListExchangesExactlyTheGhostsTheyNeed) {
    checkGhostsOfSomeRows(NeighborStorage::Cells);
}

TEST(MpiHalo, RowsMatchOneRank3dPeriodic) {
    checkAgainstOneRank<3>(true, NeighborCriterion::Gather, test::Layout::Random);
}

TEST(MpiHalo, RowsMatchOneRank3dPeriodicSymmetric) {
    checkAgainstOneRank<3>(true, NeighborCriterion::Symmetric, test::Layout::Random);
}

TEST(MpiHalo, RowsMatchOneRank3dOpen) {
    checkAgainstOneRank<3>(false, NeighborCriterion::Symmetric, test::Layout::Random);
}

TEST(MpiHalo, RowsMatchOneRank2dLatticePeriodic) {
    checkAgainstOneRank<2>(true, NeighborCriterion::Gather, test::Layout::Lattice);
}

TEST(MpiHalo, RowsMatchOneRank1dOpen) {
    checkAgainstOneRank<1>(false, NeighborCriterion::Gather, test::Layout::Random);
}

TEST(MpiHalo, RowsMatchOneRankAfterDriftWithoutMigration3dPeriodic) {
    checkAgainstOneRank<3>(true, NeighborCriterion::Symmetric, test::Layout::Random, 0.05);
}

TEST(MpiHalo, RowsMatchOneRankAfterDriftWithoutMigration1dOpen) {
    checkAgainstOneRank<1>(false, NeighborCriterion::Gather, test::Layout::Random, 0.05);
}

} // namespace
