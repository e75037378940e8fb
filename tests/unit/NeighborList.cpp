//! \brief Neighbour lists against brute force, periodic wrap included, on every host back end.
#include "neighbors/NeighborList.hpp"
#include "comm/Halo.hpp"
#include "neighbors/PeriodicLayout.hpp"
#include "support/RandomParticles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using namespace billow;
using Pair = std::tuple<Index, Index, int>; // (i, source particle of j, image code of j)

struct Scenario {
    Index n;
    double L, h_min, h_max;
    test::Layout layout;
    bool periodic;
    NeighborCriterion criterion;
};

const char* storageName(const NeighborStorage storage) {
    return storage == NeighborStorage::Bits    ? "bits"
           : storage == NeighborStorage::Cells ? "cells"
                                               : "indices";
}

constexpr int kIdentityImage(int dim) {
    return dim == 1 ? 1 : (dim == 2 ? 4 : 13);
}

// The pairs billow lists, as (i, source of j, image of j). Along the dimensions of `wrap` the
// grid wraps and the halo has no copies: there a pair's image is the nearest one.
template <int Dim, class Space>
std::vector<Pair> billowPairs(ParticleSet<Dim>& p, const Box<Dim>& box, const Scenario& s,
                              NeighborStorage storage, NeighborList<Dim, Space>* out = nullptr,
                              ScalarView<>* radius_out = nullptr, unsigned wrap = 0) {
    const double width = 2.0 * s.h_max;
    const auto plan = buildHaloPlan(p, box, width, wrap);
    updateGhosts(p, box, plan, FieldBit::Position | FieldBit::SmoothingLength);
    const Index total = p.nTotal();
    ScalarView<> radius("radius", total);
    const auto h = p.h;
    Kokkos::parallel_for(
        "test::radius", Kokkos::RangePolicy<ExecSpace>(0, total),
        KOKKOS_LAMBDA(const Index i) { radius(i) = 2.0 * h(i); });
    const PeriodicLayout<Dim> layout = periodicLayout(box, width, wrap);
    const auto grid = CellGrid<Dim>::make(layout.lo, layout.hi, width, 1 << 22, 2, wrap);
    auto list = buildNeighborList<Dim, Space>(p.x, radius, p.nLocal(), total, grid, s.criterion, {},
                                              storage);
    const ListedRows rows = listedRows(list);
    const auto& offsets = rows.offsets;
    const auto& nbrs = rows.neighbors;
    const auto source = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.source);
    const auto image = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.image);
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
    std::vector<Pair> pairs;
    for (Index i = 0; i < p.nLocal(); ++i)
        for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = nbrs[k];
            const bool local = j < p.nLocal();
            int code = local ? kIdentityImage(Dim) : image(j - p.nLocal());
            for (int d = 0, stride = 1; d < Dim; ++d, stride *= 3) {
                const double dx = x(i, d) - x(j, d);
                if ((wrap >> d & 1u) != 0) // the nearest image's shift of j: +-1 past L/2
                    code += (dx > 0.5 * s.L ? 1 : (dx < -0.5 * s.L ? -1 : 0)) * stride;
            }
            pairs.emplace_back(i, local ? j : source(j - p.nLocal()), code);
        }
    std::sort(pairs.begin(), pairs.end());
    if (out)
        *out = list;
    if (radius_out)
        *radius_out = radius;
    return pairs;
}

// Pairs with r2 within this relative distance of R^2 may fall either way on a device whose
// compiler fuses multiply-adds (nvcc's default): they are checked only on host back ends.
constexpr double kBorderline = 1e-12;

template <int Dim>
std::vector<Pair> brutePairs(const ParticleSet<Dim>& p, const Scenario& s,
                             std::vector<Pair>& borderline) {
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.h);
    int images = 1;
    for (int d = 0; d < Dim; ++d)
        images *= s.periodic ? 3 : 1;
    std::vector<Pair> pairs;
    for (Index i = 0; i < p.nLocal(); ++i)
        for (Index j = 0; j < p.nLocal(); ++j)
            for (int k = 0; k < images; ++k) {
                int rest = k, code = 0, stride = 1;
                double r2 = 0.0;
                for (int d = 0; d < Dim; ++d) {
                    const int shift = s.periodic ? rest % 3 - 1 : 0;
                    rest /= 3;
                    code += (shift + 1) * stride;
                    stride *= 3;
                    // The same arithmetic as the halo's ghost positions and the list's test.
                    const double dx = x(i, d) - (x(j, d) + shift * s.L);
                    r2 += dx * dx;
                }
                if (i == j && code == kIdentityImage(Dim))
                    continue;
                double R = 2.0 * h(i);
                if (s.criterion == NeighborCriterion::Symmetric)
                    R = std::max(R, 2.0 * h(j));
                if (r2 < R * R)
                    pairs.emplace_back(i, j, code);
                if (std::abs(r2 - R * R) <= kBorderline * R * R)
                    borderline.emplace_back(i, j, code);
            }
    std::sort(pairs.begin(), pairs.end());
    std::sort(borderline.begin(), borderline.end());
    return pairs;
}

// Every pair in `differ` is within round-off of its support radius.
void expectOnlyBorderline(const std::vector<Pair>& differ, const std::vector<Pair>& borderline) {
    for (const auto& pair : differ)
        EXPECT_TRUE(std::binary_search(borderline.begin(), borderline.end(), pair))
            << "pair (" << std::get<0>(pair) << ", " << std::get<1>(pair) << ", image "
            << std::get<2>(pair) << ") differs and is not within round-off of the support radius";
}

template <int Dim>
void checkAgainstBruteForce(const Scenario& s) {
    auto p = test::makeParticles<Dim>(s.n, s.L, s.h_min, s.h_max, s.layout, 42 + Dim);
    Box<Dim> box;
    for (int d = 0; d < Dim; ++d)
        box.length[d] = s.L;
    box.periodic = s.periodic;
    std::vector<Pair> borderline;
    const auto expected = brutePairs<Dim>(p, s, borderline);
    ASSERT_GT(expected.size(), static_cast<std::size_t>(s.n)); // a meaningful test has pairs
    // Copies in every dimension; in a periodic box long enough, nearest images in every
    // dimension (the driver's choice there) and in all but the last (a thin box's choice).
    std::vector<unsigned> wraps{0u};
    if (s.periodic && s.L >= 2.5 * 2.0 * s.h_max) {
        wraps.push_back((1u << Dim) - 1);
        if (Dim > 1)
            wraps.push_back((1u << (Dim - 1)) - 1);
    }
    for (const unsigned wrap : wraps)
        for (const auto storage :
             {NeighborStorage::Indices, NeighborStorage::Bits, NeighborStorage::Cells}) {
            SCOPED_TRACE(storageName(storage));
            SCOPED_TRACE("dimensions that wrap: " + std::to_string(wrap));
            const auto found =
                billowPairs<Dim, ExecSpace>(p, box, s, storage, nullptr, nullptr, wrap);
            std::vector<Pair> differ;
            std::set_symmetric_difference(found.begin(), found.end(), expected.begin(),
                                          expected.end(), std::back_inserter(differ));
            // Host back ends run the brute force's own arithmetic with copies: the sets match
            // exactly. A nearest image's separation, (x_i - x_j) - L, may round otherwise than
            // a copy's, x_i - (x_j + L), and a device may fuse multiply-adds.
            if (std::is_same_v<MemSpace, Kokkos::HostSpace> && wrap == 0)
                EXPECT_TRUE(differ.empty()) << differ.size() << " pairs differ";
            else
                expectOnlyBorderline(differ, borderline);
        }
}

TEST(NeighborList, MatchesBruteForce1dPeriodic) {
    checkAgainstBruteForce<1>(
        {300, 10.0, 0.2, 0.5, test::Layout::Random, true, NeighborCriterion::Gather});
}
TEST(NeighborList, MatchesBruteForce2dPeriodic) {
    checkAgainstBruteForce<2>(
        {800, 10.0, 0.3, 0.7, test::Layout::Random, true, NeighborCriterion::Gather});
}
TEST(NeighborList, MatchesBruteForce3dPeriodic) {
    checkAgainstBruteForce<3>(
        {1500, 10.0, 0.5, 1.0, test::Layout::Random, true, NeighborCriterion::Gather});
}
TEST(NeighborList, MatchesBruteForce3dPeriodicSymmetric) {
    checkAgainstBruteForce<3>(
        {1500, 10.0, 0.4, 1.0, test::Layout::Random, true, NeighborCriterion::Symmetric});
}
TEST(NeighborList, MatchesBruteForce3dLatticePeriodic) {
    // Lattice points sit at exactly tied distances: a strict test of the r < R boundary.
    checkAgainstBruteForce<3>(
        {1000, 10.0, 0.75, 0.75, test::Layout::Lattice, true, NeighborCriterion::Gather});
}
TEST(NeighborList, MatchesBruteForce2dLatticeOpen) {
    checkAgainstBruteForce<2>(
        {900, 10.0, 0.4, 0.8, test::Layout::Lattice, false, NeighborCriterion::Symmetric});
}
TEST(NeighborList, MatchesBruteForce1dOpen) {
    checkAgainstBruteForce<1>(
        {400, 10.0, 0.1, 0.3, test::Layout::Random, false, NeighborCriterion::Gather});
}
TEST(NeighborList, MatchesBruteForceWithFewCells) {
    // Support comparable to the box: a few-cell grid, where a naive stencil visits cells twice.
    checkAgainstBruteForce<2>(
        {200, 4.0, 0.8, 1.0, test::Layout::Random, true, NeighborCriterion::Symmetric});
}
TEST(NeighborList, MatchesBruteForceWithHaloWiderThanHalfTheBox) {
    // 2h_max = 3.2 > L/2: particles see both images of a neighbour and images of themselves.
    checkAgainstBruteForce<3>(
        {300, 4.0, 1.0, 1.6, test::Layout::Random, true, NeighborCriterion::Symmetric});
}
TEST(NeighborList, MatchesBruteForceWithNearestImagesInAShortBox) {
    // L = 2.6 search radii: 5 cells of 2 per radius, as wide as the stencil, which then takes
    // each dimension whole; every candidate may be nearer through an edge.
    checkAgainstBruteForce<3>(
        {400, 10.0, 1.5, 1.9, test::Layout::Random, true, NeighborCriterion::Symmetric});
}
TEST(NeighborList, MatchesBruteForce1dLatticePeriodic) {
    checkAgainstBruteForce<1>(
        {200, 10.0, 0.125, 0.125, test::Layout::Lattice, true, NeighborCriterion::Gather});
}
TEST(NeighborList, MatchesBruteForce2dLatticePeriodicMixedH) {
    checkAgainstBruteForce<2>(
        {900, 10.0, 0.35, 0.8, test::Layout::Lattice, true, NeighborCriterion::Symmetric});
}

// The list of a periodic 3D scenario in each form, and its particles; `wrap` as billowPairs'.
struct AllForms {
    ParticleSet<3> p;
    NeighborList<3, ExecSpace> bits, indices, cells;
};
AllForms allForms(const Scenario& s, unsigned seed, unsigned wrap = 0) {
    AllForms f{test::makeParticles<3>(s.n, s.L, s.h_min, s.h_max, s.layout, seed), {}, {}, {}};
    Box<3> box{{{s.L, s.L, s.L}}, true};
    billowPairs<3, ExecSpace>(f.p, box, s, NeighborStorage::Bits, &f.bits, nullptr, wrap);
    billowPairs<3, ExecSpace>(f.p, box, s, NeighborStorage::Indices, &f.indices, nullptr, wrap);
    billowPairs<3, ExecSpace>(f.p, box, s, NeighborStorage::Cells, &f.cells, nullptr, wrap);
    return f;
}

// Checks every row of a periodic 3D scenario's bit or Cells list against a reference that
// enumerates the row's stencil on the host, candidate by candidate, at the build's positions:
// the decoder must give exactly these neighbours in exactly this order, with the host batch
// (512) and with the devices' (64). With `jitter`, every position (ghosts' too) moves by up to
// that along each axis after the build: the rows must not change (a Cells list tests its
// candidates on its own copy of the build's positions). Returns the longest row. (Symmetric
// criterion; `wrap` as billowPairs': a wrapped stencil's rows come in pieces.)
std::size_t checkDecodedRows(const Scenario& s, unsigned seed, unsigned wrap = 0,
                             NeighborStorage storage = NeighborStorage::Bits, double jitter = 0.0) {
    auto p = test::makeParticles<3>(s.n, s.L, s.h_min, s.h_max, s.layout, seed);
    Box<3> box{{{s.L, s.L, s.L}}, true};
    NeighborList<3, ExecSpace> list;
    ScalarView<> radius;
    billowPairs<3, ExecSpace>(p, box, s, storage, &list, &radius, wrap);
    // A copy (create_mirror_view would alias p.x on a host back end), before the moves.
    const auto x = Kokkos::create_mirror(Kokkos::HostSpace(), p.x);
    Kokkos::deep_copy(x, p.x);
    if (jitter > 0.0) {
        const auto moved = Kokkos::create_mirror(Kokkos::HostSpace(), p.x);
        Kokkos::deep_copy(moved, x);
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> offset(-jitter, jitter);
        for (std::size_t j = 0; j < moved.extent(0); ++j)
            for (int d = 0; d < 3; ++d)
                moved(j, d) += offset(random);
        Kokkos::deep_copy(p.x, moved);
        Kokkos::deep_copy(radius, 0.0); // the list must keep its own radii too
    }
    const auto cells = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.cell_offsets);
    const auto sorted = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.sorted);
    const auto row_cell = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.row_cell);
    const ListedRows decoded = listedRows(list);
    EXPECT_EQ(decoded.neighbors.size(), list.pairs());
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.h);
    std::size_t longest = 0;
    for (Index i = 0; i < s.n; ++i) {
        std::vector<Index> expected;
        StencilRows<3> stencil(list.grid, row_cell(i));
        do {
            const int first = stencil.firstCell(list.grid);
            for (Index k = cells(first); k < cells(first + stencil.rowCells()); ++k) {
                const Index j = sorted(k);
                double r2 = 0.0;
                for (int d = 0; d < 3; ++d) {
                    const double dx = list.grid.separation(x(i, d) - x(j, d), d);
                    r2 += dx * dx;
                }
                // The Symmetric criterion, on the build's radii (billowPairs': 2 h).
                const double Rij = std::max(2.0 * h(i), 2.0 * h(j));
                if (j != i && r2 < Rij * Rij)
                    expected.push_back(j);
            }
        } while (stencil.next());
        longest = std::max(longest, expected.size());
        const std::vector<Index> row(decoded.neighbors.begin() + decoded.offsets[i],
                                     decoded.neighbors.begin() + decoded.offsets[i + 1]);
        EXPECT_EQ(row, expected) << "row " << i;
        if constexpr (std::is_same_v<MemSpace, Kokkos::HostSpace>) {
            billow::Impl::ListCursor<3, ExecSpace> bits(list, i);
            billow::Impl::CellCursor<3, ExecSpace> cells(list, i);
            const auto fill = [&](Index* batch) {
                return storage == NeighborStorage::Bits ? bits.fill<64>(batch)
                                                        : cells.fill<64>(batch);
            };
            std::vector<Index> small;
            Index batch[64];
            for (int n = fill(batch); n > 0; n = fill(batch))
                small.insert(small.end(), batch, batch + n);
            EXPECT_EQ(small, row) << "row " << i << ", batches of 64";
        }
    }
    return longest;
}

TEST(NeighborList, BitsDecodeToTheStencilCandidatesInCellOrder) {
    if (!std::is_same_v<MemSpace, Kokkos::HostSpace>)
        GTEST_SKIP() << "the reference repeats the host's arithmetic (a device may fuse it)";
    // Mixed h and random positions: empty cells and stencil rows, rows of one word and more.
    checkDecodedRows(
        {1500, 10.0, 0.4, 1.0, test::Layout::Random, true, NeighborCriterion::Symmetric}, 21);
    // Supports wider than half the box: rows longer than a host batch.
    const std::size_t longest = checkDecodedRows(
        {300, 4.0, 1.0, 1.6, test::Layout::Random, true, NeighborCriterion::Symmetric}, 22);
    EXPECT_GT(longest, 512u);
    // Nearest images along every dimension, and along x and y only: rows wrap in pieces.
    for (const unsigned wrap : {7u, 3u})
        checkDecodedRows(
            {1500, 10.0, 0.4, 1.0, test::Layout::Random, true, NeighborCriterion::Symmetric}, 23,
            wrap);
}

TEST(NeighborList, CellsRowsAreTheBuildsWhereverTheParticlesMove) {
    if (!std::is_same_v<MemSpace, Kokkos::HostSpace>)
        GTEST_SKIP() << "the reference repeats the host's arithmetic (a device may fuse it)";
    const Scenario s{
        1500, 10.0, 0.4, 1.0, test::Layout::Random, true, NeighborCriterion::Symmetric};
    for (const double jitter : {0.0, 0.3}) { // at the build's positions; moved by 0.3 radii
        SCOPED_TRACE("jitter " + std::to_string(jitter));
        checkDecodedRows(s, 31, 0u, NeighborStorage::Cells, jitter);
        checkDecodedRows(s, 32, 7u, NeighborStorage::Cells, jitter);
        // Rows longer than a host batch.
        const std::size_t longest = checkDecodedRows(
            {300, 4.0, 1.0, 1.6, test::Layout::Random, true, NeighborCriterion::Symmetric}, 33, 0u,
            NeighborStorage::Cells, jitter);
        EXPECT_GT(longest, 512u);
    }
}

TEST(NeighborList, EveryFormHoldsTheSameRowsInTheSameOrder) {
    for (const unsigned wrap : {0u, 7u}) { // ghost copies; nearest images, rows in pieces
        SCOPED_TRACE("dimensions that wrap: " + std::to_string(wrap));
        const AllForms f = allForms(
            {1500, 10.0, 0.4, 1.0, test::Layout::Random, true, NeighborCriterion::Symmetric}, 9,
            wrap);
        ASSERT_EQ(f.bits.storage, NeighborStorage::Bits);
        ASSERT_EQ(f.indices.storage, NeighborStorage::Indices);
        ASSERT_EQ(f.cells.storage, NeighborStorage::Cells);
        ASSERT_EQ(f.bits.pairs(), f.indices.pairs());
        ASSERT_EQ(f.cells.pairs(), f.indices.pairs());
        const ListedRows a = listedRows(f.bits);
        const ListedRows b = listedRows(f.indices);
        const ListedRows c = listedRows(f.cells);
        EXPECT_EQ(a.offsets, b.offsets);
        EXPECT_EQ(a.neighbors, b.neighbors);
        EXPECT_EQ(c.offsets, b.offsets);
        EXPECT_EQ(c.neighbors, b.neighbors);
    }
}

TEST(NeighborList, BitsTakeAFractionOfTheIndicesAndCellsLess) {
    // 92 neighbours per particle (lattice vectors shorter than 3 spacings) and ~450 stencil
    // candidates: with the cell order and per-row words, ~80 bytes per particle against the
    // indices' 368 (4 per entry) plus 8 for the row's offset. A Cells list keeps the cell
    // order and the build's positions and radii in it, 4 + 24 + 8 per particle (nearest
    // images: no ghosts; and a few places of padding), the rows' cells and places, 4 + 4, and
    // the cell offsets.
    const Index n = 8000;
    const AllForms f = allForms(
        {n, 10.0, 0.75, 0.75, test::Layout::Lattice, true, NeighborCriterion::Gather}, 3, 7u);
    ASSERT_EQ(f.indices.pairs(), 92u * n);
    EXPECT_EQ(f.indices.bytes(), 4 * f.indices.pairs() + 8u * (n + 1));
    EXPECT_LT(3 * f.bits.bytes(), f.indices.bytes()) << f.bits.bytes() << " bytes";
    EXPECT_EQ(f.cells.bytes(), (4 + 24 + 8 + 4 + 4) * std::size_t(n) +
                                   (24 + 8) * std::size_t(NeighborList<3>::kPadding) +
                                   4 * f.cells.cell_offsets.extent(0));
    EXPECT_LT(f.cells.bytes(), f.bits.bytes()) << f.cells.bytes() << " bytes";
}

#if defined(KOKKOS_ENABLE_SERIAL) && defined(KOKKOS_ENABLE_OPENMP)
TEST(NeighborList, SerialAndOpenMPAgreeExactly) {
    const Scenario s{600, 10.0, 0.3, 0.6, test::Layout::Random, true, NeighborCriterion::Gather};
    auto p_serial = test::makeParticles<3>(s.n, s.L, s.h_min, s.h_max, s.layout, 5);
    auto p_openmp = test::makeParticles<3>(s.n, s.L, s.h_min, s.h_max, s.layout, 5);
    Box<3> box{{{s.L, s.L, s.L}}, true};
    NeighborList<3, Kokkos::Serial> serial;
    NeighborList<3, Kokkos::OpenMP> openmp;
    // Nearest images along x and y, copies along z: both forms in one list.
    billowPairs<3, Kokkos::Serial>(p_serial, box, s, NeighborStorage::Bits, &serial, nullptr, 3u);
    billowPairs<3, Kokkos::OpenMP>(p_openmp, box, s, NeighborStorage::Bits, &openmp, nullptr, 3u);
    ASSERT_EQ(serial.pairs(), openmp.pairs());
    const ListedRows a = listedRows(serial);
    const ListedRows b = listedRows(openmp);
    ASSERT_EQ(a.neighbors.size(), serial.pairs());
    ASSERT_EQ(a.offsets, b.offsets);
    for (std::size_t k = 0; k < serial.pairs(); ++k)
        ASSERT_EQ(a.neighbors[k], b.neighbors[k]) << "entry " << k;
}
#endif

} // namespace
