//! \brief Which cells of a stencil can hold a neighbour of a particle: the distance from its
//! position to each cell's box, for the Cells list.
#pragma once

#include "Math.hpp"
#include "neighbors/CellGrid.hpp"

namespace billow {

//! The reach R of particle i around its position x_i, over the stencil of the cell c the sort
//! put it in: a cell whose box lies R or farther from x_i holds no candidate within R of x_i
//! (positions of the sort). The boxes are the binning's: along a dimension that does not wrap,
//! the edge cells reach to infinity, as CellGrid::coord clamps. Where a dimension wraps with a
//! stencil as wide as the grid, the distance to a cell has no one image, and every cell is
//! kept. From a position within one cell of c it keeps these cells and perhaps more: a row's
//! middle cell is never skipped (farther out, the distances along a row no longer fall
//! towards c, and cells in reach could be skipped).
template <int Dim>
struct StencilReach {
    //! The widest stencil whose distances it keeps: 4 cells either way (the driver's is 2).
    static constexpr int kHalf = 4;
    //! The squared distance from x_i to the cells at offset o - kHalf from c, per dimension:
    //! computed once per row, each stencil row then adds two of them (the distances and the
    //! clip per stencil row took half the cursor's time).
    double g2[Dim][2 * kHalf + 1];
    double R2;   //!< R^2, widened against rounding (keeping a cell costs nothing)
    bool active; //!< false: every cell is kept

    //! Aims the reach at R around `xi` over the stencil of cell `c` (in place: the cursor of
    //! every row holds one, and a stored list's rows never aim theirs).
    KOKKOS_INLINE_FUNCTION void aim(const CellGrid<Dim>& grid, const int* c, const double* xi,
                                    const double R) {
        active = true;
        double smallest = 1e300;
        for (int d = 0; d < Dim; ++d) {
            active = active && grid.reach[d] <= kHalf &&
                     (grid.period[d] == 0.0 || grid.n[d] > 2 * grid.reach[d] + 2);
            const double size = 1.0 / grid.inv_size[d];
            smallest = size < smallest ? size : smallest;
            // x_i in cells from the lower edge of c (of the nearest image where d wraps).
            double t = (xi[d] - grid.lo[d]) * grid.inv_size[d] - c[d];
            if (grid.period[d] > 0.0)
                t -= grid.n[d] * math::nearbyint(t / grid.n[d]);
            // Every entry, the stencil's and past it: nothing read is left unset.
            for (int o = 0; o <= 2 * kHalf; ++o) {
                const double g = gap(grid, d, c[d] - kHalf + o, c[d], t) * size;
                g2[d][o] = g * g;
            }
        }
        // Relative to R, and to the cells' size for the rounding of x_i in cell units.
        const double widened = R * (1.0 + 1e-9) + 1e-9 * smallest;
        R2 = widened * widened;
    }

    //! The distance in cells along d from t (x_i in cells from c's lower edge) to the cells at
    //! unwrapped coordinate s of a stencil around c (d's own).
    KOKKOS_INLINE_FUNCTION static double gap(const CellGrid<Dim>& grid, const int d, const int s,
                                             const int c, const double t) {
        const bool wraps = grid.period[d] > 0.0;
        const double lower = !wraps && s <= 0 ? -1e300 : double(s - c);
        const double upper = !wraps && s >= grid.n[d] - 1 ? 1e300 : double(s - c + 1);
        return lower > t ? lower - t : (t > upper ? t - upper : 0.0);
    }

    //! The squared distance from x_i to the current row of `rows` (the stencil of c) along
    //! dimensions 1 .. Dim-1.
    KOKKOS_INLINE_FUNCTION double rowGap2(const StencilRows<Dim>& rows, const int* c) const {
        double gap2 = 0.0;
        for (int d = 1; d < Dim; ++d)
            gap2 += g2[d][rows.s[d] - c[d] + kHalf];
        return gap2;
    }

    //! The unwrapped x cells [first, last] within reach in a row at squared distance `gap2`
    //! (< R2) along the other dimensions; c0 = c[0]. The distances grow away from c0 either
    //! way, so the cells out of reach are the outermost: counted without a branch.
    KOKKOS_INLINE_FUNCTION void xCells(const CellGrid<Dim>& grid, const int c0, const double gap2,
                                       int& first, int& last) const {
        const double rest = R2 - gap2;
        const int r = grid.reach[0];
        int below = 0, above = 0;
        for (int o = 1; o <= kHalf; ++o) {
            below += o <= r && g2[0][kHalf - o] >= rest ? 1 : 0;
            above += o <= r && g2[0][kHalf + o] >= rest ? 1 : 0;
        }
        first = c0 - r + below;
        last = c0 + r - above;
    }
};

} // namespace billow
