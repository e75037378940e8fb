//! \brief Which cells of a stencil can hold a neighbour of a particle that has moved since the
//! cell sort: the distance from its position now to each cell's box, for the Cells list.
#pragma once

#include "Math.hpp"
#include "neighbors/CellGrid.hpp"

namespace billow {

//! The reach R of particle i around its position now, x_i, over the stencil of the cell c it
//! was sorted into. A cell whose box lies R or farther from x_i held no candidate within R of
//! x_i at the sort, and holds none within R - d now if the particles have moved by d at most
//! since (the driver rebuilds before d uses up the skin). The boxes are the binning's: along a
//! dimension that does not wrap, the edge cells reach to infinity, as CellGrid::coord clamps.
//! Where a dimension wraps with a stencil as wide as the grid, the distance to a cell has no
//! one image, and every cell is kept.
template <int Dim>
struct StencilReach {
    double t[Dim] = {};    //!< x_i in cells, from the lower edge of c (the nearest image)
    double size[Dim] = {}; //!< the cells' edges
    double R2 = 0.0;       //!< R^2, widened against rounding (keeping a cell costs nothing)
    bool active = false;   //!< false: every cell is kept

    StencilReach() = default;
    //! The reach R around `xi` of the stencil of cell `c`.
    KOKKOS_INLINE_FUNCTION StencilReach(const CellGrid<Dim>& grid, const int* c, const double* xi,
                                        const double R) {
        active = true;
        for (int d = 0; d < Dim; ++d) {
            size[d] = 1.0 / grid.inv_size[d];
            t[d] = (xi[d] - grid.lo[d]) * grid.inv_size[d] - c[d];
            if (grid.period[d] > 0.0) {
                t[d] -= grid.n[d] * math::nearbyint(t[d] / grid.n[d]);
                active = active && grid.n[d] > 2 * grid.reach[d] + 2;
            }
        }
        const double widened = R * (1.0 + 1e-9);
        R2 = widened * widened;
    }

    //! The distance in cells along d from x_i to the cells at unwrapped coordinate s of a
    //! stencil around c[d].
    KOKKOS_INLINE_FUNCTION double gap(const CellGrid<Dim>& grid, const int d, const int s,
                                      const int c) const {
        const bool wraps = grid.period[d] > 0.0;
        const double lower = !wraps && s <= 0 ? -1e300 : double(s - c);
        const double upper = !wraps && s >= grid.n[d] - 1 ? 1e300 : double(s - c + 1);
        return lower > t[d] ? lower - t[d] : (t[d] > upper ? t[d] - upper : 0.0);
    }

    //! The squared distance from x_i to the current row of `rows` (the stencil of c) along
    //! dimensions 1 .. Dim-1.
    KOKKOS_INLINE_FUNCTION double rowGap2(const CellGrid<Dim>& grid, const StencilRows<Dim>& rows,
                                          const int* c) const {
        double gap2 = 0.0;
        for (int d = 1; d < Dim; ++d) {
            const double g = gap(grid, d, rows.s[d], c[d]) * size[d];
            gap2 += g * g;
        }
        return gap2;
    }

    //! The unwrapped x cells [first, last] within reach in a row at squared distance `gap2`
    //! (< R2) along the other dimensions; c0 = c[0].
    KOKKOS_INLINE_FUNCTION void xCells(const CellGrid<Dim>& grid, const int c0, const double gap2,
                                       int& first, int& last) const {
        const double half = math::sqrt(R2 - gap2) * grid.inv_size[0];
        // Cells [q, q + 1) from c's lower edge meeting (t - half, t + half); the bounds are
        // clamped first, as a far position's cell offsets would not fit in an int.
        const double lo = t[0] - half < -1e9 ? -1e9 : t[0] - half;
        const double hi = t[0] + half > 1e9 ? 1e9 : t[0] + half;
        first = c0 + static_cast<int>(math::floor(lo));
        last = c0 - static_cast<int>(math::floor(-hi)) - 1;
        if (grid.period[0] == 0.0) { // the edge cells reach to infinity
            first = first > grid.n[0] - 1 ? grid.n[0] - 1 : first;
            last = last < 0 ? 0 : last;
        }
    }
};

} // namespace billow
