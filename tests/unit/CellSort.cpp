//! \brief Counting sort by cell: every particle once, in its own cell, in index order.
#include "neighbors/CellSort.hpp"
#include "support/RandomParticles.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace billow;

template <int Dim>
void checkCellSort(test::Layout layout) {
    auto p = test::makeParticles<Dim>(3000, 10.0, 0.1, 0.2, layout, 7);
    kernels::Vec<Dim> lo, hi;
    for (int d = 0; d < Dim; ++d) {
        lo[d] = 0.0;
        hi[d] = 10.0;
    }
    const auto grid = CellGrid<Dim>::make(lo, hi, 0.7, 1 << 20);
    const auto r = cellSort<Dim>(p.x, p.nLocal(), grid);
    const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r.cell_offsets);
    const auto sorted = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r.sorted);
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
    ASSERT_EQ(offsets(grid.count()), p.nLocal());
    std::vector<int> seen(p.nLocal(), 0);
    for (int c = 0; c < grid.count(); ++c) {
        for (Index k = offsets(c); k < offsets(c + 1); ++k) {
            const Index i = sorted(k);
            ++seen[i];
            int coords[Dim];
            for (int d = 0; d < Dim; ++d)
                coords[d] =
                    std::min(grid.n[d] - 1, static_cast<int>((x(i, d) - 0.0) * (grid.n[d] / 10.0)));
            EXPECT_EQ(grid.linear(coords), c);
            if (k > offsets(c)) {
                EXPECT_LT(sorted(k - 1), i);
            }
        }
    }
    for (Index i = 0; i < p.nLocal(); ++i)
        EXPECT_EQ(seen[i], 1);
}

TEST(CellSort, Random1d) {
    checkCellSort<1>(test::Layout::Random);
}
TEST(CellSort, Random2d) {
    checkCellSort<2>(test::Layout::Random);
}
TEST(CellSort, Random3d) {
    checkCellSort<3>(test::Layout::Random);
}
TEST(CellSort, Lattice3d) {
    checkCellSort<3>(test::Layout::Lattice);
}

TEST(CellGrid, ClampsOutsidePositionsToEdgeCells) {
    kernels::Vec<2> lo{{0.0, 0.0}}, hi{{4.0, 4.0}};
    const auto g = CellGrid<2>::make(lo, hi, 1.0, 100, 1);
    EXPECT_EQ(g.n[0], 4);
    EXPECT_EQ(g.reach[0], 1);
    EXPECT_EQ(g.coord(-3.0, 0), 0);
    EXPECT_EQ(g.coord(4.0, 0), 3);
    EXPECT_EQ(g.coord(1e9, 1), 3);
}

TEST(CellGrid, CapsTheCellCount) {
    kernels::Vec<3> lo{{0.0, 0.0, 0.0}}, hi{{1.0, 1.0, 1.0}};
    const auto g = CellGrid<3>::make(lo, hi, 1e-4, 1000);
    EXPECT_LE(g.count(), 1000);
    EXPECT_GE(1.0 / g.n[0], 0.5e-4); // cells never shrink below radius / per_radius
}

TEST(CellGrid, ReachCoversTheSearchRadius) {
    kernels::Vec<3> lo{{0.0, 0.0, -1.0}}, hi{{10.0, 7.0, 1.0}};
    for (int per_radius : {1, 2, 3}) {
        const auto g = CellGrid<3>::make(lo, hi, 0.9, 1 << 20, per_radius);
        for (int d = 0; d < 3; ++d) {
            EXPECT_GE(g.reach[d] / g.inv_size[d], 0.9) << "d " << d;
            EXPECT_LE(g.reach[d], per_radius) << "d " << d;
        }
    }
}

} // namespace
