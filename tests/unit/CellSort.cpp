//! \brief Counting sort by cell: every particle once, in its own cell, in index order; the
//! grid's stencil and nearest images where it wraps.
#include "neighbors/CellSort.hpp"
#include "neighbors/PeriodicLayout.hpp"
#include "neighbors/StencilReach.hpp"
#include "support/RandomParticles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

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

// Visits of each cell by the stencil of cell `c` in a 2D grid that wraps along x and/or y.
std::vector<int> stencilVisits(const CellGrid<2>& g, const int* c) {
    std::vector<int> visits(g.count(), 0);
    StencilRows<2> rows(g, c);
    do {
        const int first = rows.firstCell(g);
        for (int k = first; k < first + rows.rowCells(); ++k)
            ++visits[k];
    } while (rows.next());
    return visits;
}

TEST(StencilRows, WrapsVisitingEachCellWithinReachOnce) {
    // n cells of unit width, reach 1 or 2: narrower grids than the stencil (n < 2 reach + 1)
    // take the whole dimension; wider ones wrap the stencil around the edges.
    for (const int n : {1, 2, 3, 4, 5, 6, 9})
        for (const double radius : {1.0, 2.0})
            for (const unsigned wrap : {1u, 2u, 3u}) {
                kernels::Vec<2> lo{{0.0, 0.0}}, hi{{double(n), double(n)}};
                const auto g = CellGrid<2>::make(lo, hi, radius, 1 << 20, int(radius), wrap);
                ASSERT_EQ(g.n[0], n);
                const int reach = g.reach[0];
                for (int cx = 0; cx < n; ++cx)
                    for (int cy = 0; cy < n; ++cy) {
                        const int c[2] = {cx, cy};
                        const auto visits = stencilVisits(g, c);
                        for (int x = 0; x < n; ++x)
                            for (int y = 0; y < n; ++y) {
                                // Distance in cells, around the edges where d wraps.
                                auto apart = [&](int a, int b, int d) {
                                    const int plain = a > b ? a - b : b - a;
                                    const bool wraps = (wrap >> d & 1u) != 0;
                                    return wraps && n - plain < plain ? n - plain : plain;
                                };
                                const bool within =
                                    apart(x, cx, 0) <= reach && apart(y, cy, 1) <= reach;
                                EXPECT_EQ(visits[g.linear(std::array<int, 2>{x, y}.data())],
                                          within ? 1 : 0)
                                    << "n " << n << ", reach " << reach << ", wrap " << wrap
                                    << ", stencil of (" << cx << ", " << cy << "), cell (" << x
                                    << ", " << y << ")";
                            }
                    }
            }
}

// The cells (coordinates relative to c) of the stencil of c that StencilReach keeps in reach R
// of xi, visited row by row as the Cells cursor does (one piece per row: c away from edges
// that wrap).
std::vector<std::array<int, 3>> cellsInReach(const CellGrid<3>& g, const int* c, const double* xi,
                                             double R) {
    StencilReach<3> reach;
    reach.aim(g, c, xi, R);
    std::vector<std::array<int, 3>> kept;
    StencilRows<3> rows(g, c);
    do {
        const int u0 = rows.lo[0], u1 = rows.hi[0];
        const double gap2 = reach.rowGap2(rows, c);
        if (!(gap2 < reach.R2))
            continue;
        int first, last;
        reach.xCells(g, c[0], gap2, first, last);
        for (int u = std::max(first, u0); u <= std::min(last, u1); ++u)
            kept.push_back({u - c[0], rows.s[1] - c[1], rows.s[2] - c[2]});
    } while (rows.next());
    std::sort(kept.begin(), kept.end());
    return kept;
}

TEST(StencilReach, KeepsTheCellsWhoseBoxesLieWithinReach) {
    // Unit cells, R = 2 (reach 2), c in the middle of a periodic grid of 20^3.
    const kernels::Vec<3> lo{{0.0, 0.0, 0.0}}, hi{{20.0, 20.0, 20.0}};
    const auto g = CellGrid<3>::make(lo, hi, 2.0, 1 << 20, 2, 7u);
    ASSERT_EQ(g.reach[0], 2);
    const int c[3] = {10, 10, 10};
    // From the cell's centre a cell q away is max(0, |q| - 1/2) per axis away: within 2 unless
    // two axes have |q| = 2 (2 x 1.5^2 > 4), so 125 - 44 cells are kept.
    const double centre[3] = {10.5, 10.5, 10.5};
    EXPECT_EQ(cellsInReach(g, c, centre, 2.0).size(), 81u);
    // From anywhere in the cell (where the sort put x_i), exactly the cells whose boxes
    // [q, q + 1) lie nearer than R; from around it, those and maybe more (a cell of the
    // stencil's middle column is never skipped).
    std::mt19937 random(5);
    std::uniform_real_distribution<double> inside(10.0, 11.0), around(9.7, 11.3);
    for (int trial = 0; trial < 400; ++trial) {
        const bool in_cell = trial < 200;
        double xi[3];
        for (double& x : xi)
            x = in_cell ? inside(random) : around(random);
        const double R = 1.5 + 0.25 * (trial % 3);
        std::vector<std::array<int, 3>> expected;
        for (int qx = -2; qx <= 2; ++qx)
            for (int qy = -2; qy <= 2; ++qy)
                for (int qz = -2; qz <= 2; ++qz) {
                    const int q[3] = {qx, qy, qz};
                    double d2 = 0.0;
                    for (int d = 0; d < 3; ++d) {
                        const double lower = c[d] + q[d], upper = lower + 1.0;
                        const double gap = std::max({0.0, lower - xi[d], xi[d] - upper});
                        d2 += gap * gap;
                    }
                    if (d2 < R * R)
                        expected.push_back({qx, qy, qz});
                }
        const auto kept = cellsInReach(g, c, xi, R);
        if (in_cell)
            EXPECT_EQ(kept, expected) << "trial " << trial;
        else
            EXPECT_TRUE(std::includes(kept.begin(), kept.end(), expected.begin(), expected.end()))
                << "trial " << trial;
    }
}

TEST(StencilReach, EdgeCellsOfAnOpenGridReachToInfinity) {
    // A particle 5 cells beyond the top x cell of an open grid, clamped into it: that cell's
    // clamped positions may lie next to it, so the cell stays in reach.
    const kernels::Vec<3> lo{{0.0, 0.0, 0.0}}, hi{{20.0, 20.0, 20.0}};
    const auto g = CellGrid<3>::make(lo, hi, 2.0, 1 << 20, 2, 0u);
    const int c[3] = {19, 10, 10};
    const double xi[3] = {24.5, 10.5, 10.5};
    const auto kept = cellsInReach(g, c, xi, 2.0);
    EXPECT_TRUE(std::find(kept.begin(), kept.end(), std::array<int, 3>{0, 0, 0}) != kept.end());
    // The cells below it are 5 or more cells away.
    for (const auto& q : kept)
        EXPECT_EQ(q[0], 0);
}

// The driver's rule: nearest images along a periodic dimension at least four search widths
// long, the grid over one period there and over the box and a width either side elsewhere.
TEST(PeriodicLayout, NearestImagesFromFourSearchWidths) {
    const Box<3> box{{{4.0, 3.999, 10.0}}, true};
    const auto layout = periodicLayout(box, 1.0);
    EXPECT_EQ(layout.wrap, 0b101u);
    const double lo[3] = {0.0, -1.0, 0.0}, hi[3] = {4.0, 3.999 + 1.0, 10.0};
    for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(layout.lo[d], lo[d]) << "d " << d;
        EXPECT_EQ(layout.hi[d], hi[d]) << "d " << d;
    }
    EXPECT_EQ(nearestImageDimensions(box, 0.5), 0b111u);
    EXPECT_EQ(nearestImageDimensions(box, 3.0), 0u);
    // A mask of the caller's: copies along x even where the rule would wrap.
    const auto chosen = periodicLayout(box, 1.0, 0b100u);
    EXPECT_EQ(chosen.lo[0], -1.0);
    EXPECT_EQ(chosen.hi[0], 5.0);
}

TEST(CellGrid, SeparationIsTheNearestImageWhereTheGridWraps) {
    kernels::Vec<2> lo{{0.0, 0.0}}, hi{{4.0, 8.0}};
    const auto g = CellGrid<2>::make(lo, hi, 1.0, 100, 2, 1u); // x wraps, y does not
    EXPECT_EQ(g.period[0], 4.0);
    EXPECT_EQ(g.period[1], 0.0);
    EXPECT_EQ(g.separation(3.5, 0), -0.5);
    EXPECT_EQ(g.separation(-3.5, 0), 0.5);
    EXPECT_EQ(g.separation(1.5, 0), 1.5);
    EXPECT_EQ(g.separation(-1.5, 0), -1.5);
    EXPECT_EQ(g.separation(9.0, 0), 1.0); // the nearest of any distance's images
    // Along a dimension that does not wrap the separation is unchanged, to the bit.
    for (const double dx : {7.5, -7.5, 1e-300, -1e-300, 1e300, 0.0})
        EXPECT_EQ(g.separation(dx, 1), dx);
    EXPECT_TRUE(std::isnan(g.separation(std::nan(""), 1)));
}

} // namespace
