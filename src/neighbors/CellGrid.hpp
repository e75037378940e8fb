//! \brief Uniform grid of cells for the neighbour search, sized from the largest search radius.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"
#include "linalg/Vec.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace billow {

//! Cell geometry over [lo, hi) per dimension. Positions outside are clamped to the edge cells;
//! along a dimension that does not wrap, clamping never increases a distance in cell units, so
//! every pair closer than the search radius R lies within `reach[d]` cells of each other.
//!
//! Along a dimension that wraps, [lo, hi) is one period of a periodic box, and a pair's
//! separation is the nearest image's (`separation`): a particle near one face finds its
//! neighbours across the opposite face without copies of them (ghosts), as in GIZMO's and
//! Phantom's periodic searches. This needs the period to exceed twice the largest distance a
//! listed pair can have, so that the nearest image is the only one within reach, and the
//! positions binned into such a grid to lie in [lo, hi) (wrapped): clamped, a position
//! outside would sit in the wrong cell of the period.
template <int Dim>
struct CellGrid {
    kernels::Vec<Dim> lo;         //!< lower corner
    kernels::Vec<Dim> inv_size;   //!< 1 / cell edge per dimension
    kernels::Vec<Dim> period;     //!< hi - lo along a dimension that wraps, 0 along the others
    kernels::Vec<Dim> inv_period; //!< 1 / period where it wraps, 0 along the others
    int n[Dim];                   //!< cells per dimension
    int reach[Dim];               //!< stencil half-width in cells: ceil(R / cell edge)

    //! Grid over [lo, hi) for search radius `radius`, with cells about radius / `per_radius`
    //! wide (smaller cells trim the stencil volume: (2 + 1/k)^d R^d instead of 27 R^3 at k = 1)
    //! and at most `max_cells` cells. Dimension d wraps where bit d of `wrap` is set.
    static CellGrid make(const kernels::Vec<Dim>& lo, const kernels::Vec<Dim>& hi, double radius,
                         long max_cells, int per_radius = 2, unsigned wrap = 0) {
        const double min_size = radius / per_radius;
        CellGrid g;
        // Counts in double first: extent / size can exceed any integer type for tiny radii.
        double total = 1.0;
        for (int d = 0; d < Dim; ++d) {
            const double extent = hi[d] - lo[d];
            const double cap = std::min(double(max_cells), double(INT_MAX));
            double nd = min_size > 0.0 ? std::floor(extent / min_size) : 1.0;
            nd = !(nd >= 1.0) ? 1.0 : (nd > cap ? cap : nd); // NaN becomes 1
            g.n[d] = static_cast<int>(nd);
            total *= nd;
        }
        // Too many cells (tiny radii) waste memory; coarsen uniformly until under the cap.
        while (total > max_cells) {
            total = 1.0;
            for (int d = 0; d < Dim; ++d) {
                g.n[d] = g.n[d] > 1 ? (g.n[d] + 1) / 2 : 1;
                total *= g.n[d];
            }
        }
        for (int d = 0; d < Dim; ++d) {
            g.lo[d] = lo[d];
            g.period[d] = (wrap >> d & 1u) != 0 ? hi[d] - lo[d] : 0.0;
            g.inv_period[d] = g.period[d] > 0.0 ? 1.0 / g.period[d] : 0.0;
            g.inv_size[d] = g.n[d] / (hi[d] - lo[d]);
            const double r = radius * g.inv_size[d];
            g.reach[d] = static_cast<int>(r) + (static_cast<int>(r) < r ? 1 : 0);
            if (g.reach[d] < 1)
                g.reach[d] = 1;
        }
        return g;
    }

    //! Total number of cells.
    KOKKOS_INLINE_FUNCTION int count() const {
        int c = 1;
        for (int d = 0; d < Dim; ++d)
            c *= n[d];
        return c;
    }

    //! Cell coordinate along d of position x_d, clamped to [0, n_d).
    KOKKOS_INLINE_FUNCTION int coord(double x, int d) const {
        const double s = (x - lo[d]) * inv_size[d];
        if (!(s >= 0.0)) // also catches NaN
            return 0;
        // Compare before converting: a far-away (or infinite) s does not fit in an int.
        return s >= n[d] ? n[d] - 1 : static_cast<int>(s);
    }

    //! The separation dx = x_i - x_j along d, of the nearest image where d wraps:
    //! dx - L nint(dx / L). A rounding, which compiles to one instruction without a branch,
    //! where a select's compares would become branches in scalar loops (the list build tests
    //! every candidate so). Along a dimension that does not wrap (L = 0,
    //! 1 / L = 0) it returns dx unchanged, to the bit but for the sign of a zero dx.
    KOKKOS_FORCEINLINE_FUNCTION double separation(double dx, int d) const {
        return dx - period[d] * math::nearbyint(dx * inv_period[d]);
    }

    //! Whether a candidate in the stencil of the cell at coordinates `c` (positions in the
    //! box, as at a list build) may have a nearest image other than itself: where the stencil
    //! reaches around a wrapping edge, or the grid is so short (2 reach + 2 cells or fewer)
    //! that a candidate reach + 1 cells away may be nearer through the edge.
    KOKKOS_INLINE_FUNCTION bool stencilWraps(const int* c) const {
        bool wraps = false;
        for (int d = 0; d < Dim; ++d)
            wraps = wraps || (period[d] > 0.0 && (n[d] <= 2 * reach[d] + 2 || c[d] < reach[d] ||
                                                  c[d] + reach[d] >= n[d]));
        return wraps;
    }

    //! Linear cell index from per-dimension coordinates (x fastest).
    KOKKOS_INLINE_FUNCTION int linear(const int* c) const {
        int k = c[Dim - 1];
        for (int d = Dim - 2; d >= 0; --d)
            k = k * n[d] + c[d];
        return k;
    }
};

//! The stencil of a cell as its x-rows: the cells within `reach` of it along each dimension,
//! clipped at the grid's edges, or wrapped around them along a dimension that wraps (the whole
//! dimension where the stencil is as wide as the grid), so that no cell is visited twice.
//! Cells are stored x-fastest, so each x-row is one contiguous range of the cell order, or two
//! where it wraps in x ("pieces", visited in the order of the unwrapped row). Rows come in
//! CellGrid::linear order of the unwrapped stencil.
template <int Dim>
struct StencilRows {
    int lo[Dim], hi[Dim]; //!< the stencil's cell box, inclusive, unwrapped
    int s[Dim];           //!< the current row, unwrapped (s[0] unused: see first_x)
    int first_x[2];       //!< first x cell of each piece of a row
    int count_x[2];       //!< cells of each piece
    int pieces;           //!< pieces per row: 1, or 2 where the row wraps in x
    int piece;            //!< the current piece

    StencilRows() = default;
    //! The stencil of the cell at coordinates `c`; starts at its first row.
    KOKKOS_INLINE_FUNCTION StencilRows(const CellGrid<Dim>& grid, const int* c) { clip(grid, c); }
    //! The stencil of the cell with linear index `cell` (CellGrid::linear's inverse first).
    KOKKOS_INLINE_FUNCTION StencilRows(const CellGrid<Dim>& grid, int cell) {
        int c[Dim];
        for (int d = 0; d < Dim; ++d) {
            c[d] = cell % grid.n[d];
            cell /= grid.n[d];
        }
        clip(grid, c);
    }
    //! The cells within reach of `c`, clipped at (or wrapped around) the grid's edges; the
    //! first row.
    KOKKOS_INLINE_FUNCTION void clip(const CellGrid<Dim>& grid, const int* c) {
        for (int d = 0; d < Dim; ++d) {
            const int n = grid.n[d], r = grid.reach[d];
            if (grid.period[d] > 0.0 && 2 * r + 1 < n) {
                lo[d] = c[d] - r;
                hi[d] = c[d] + r;
            } else if (grid.period[d] > 0.0) {
                lo[d] = 0;
                hi[d] = n - 1;
            } else {
                lo[d] = c[d] - r > 0 ? c[d] - r : 0;
                hi[d] = c[d] + r < n ? c[d] + r : n - 1;
            }
            s[d] = lo[d];
        }
        const int n0 = grid.n[0];
        pieces = 1;
        piece = 0;
        first_x[0] = lo[0];
        count_x[0] = hi[0] - lo[0] + 1;
        if (lo[0] < 0) { // wraps below: [lo + n, n) first, then [0, hi]
            first_x[0] = lo[0] + n0;
            count_x[0] = -lo[0];
            first_x[1] = 0;
            count_x[1] = hi[0] + 1;
            pieces = 2;
        } else if (hi[0] >= n0) { // wraps above: [lo, n) first, then [0, hi - n]
            count_x[0] = n0 - lo[0];
            first_x[1] = 0;
            count_x[1] = hi[0] - n0 + 1;
            pieces = 2;
        }
    }
    //! Linear index of the current row's (piece's) first cell.
    KOKKOS_INLINE_FUNCTION int firstCell(const CellGrid<Dim>& grid) const {
        int c[Dim];
        c[0] = first_x[piece];
        for (int d = 1; d < Dim; ++d)
            c[d] = s[d] < 0 ? s[d] + grid.n[d] : (s[d] >= grid.n[d] ? s[d] - grid.n[d] : s[d]);
        return grid.linear(c);
    }
    //! Cells in the current row (piece).
    KOKKOS_INLINE_FUNCTION int rowCells() const { return count_x[piece]; }
    //! Moves to the next piece or row (an odometer over dimensions 1..Dim-1); false past the
    //! last.
    KOKKOS_INLINE_FUNCTION bool next() {
        if (++piece < pieces)
            return true;
        piece = 0;
        int d = 1;
        while (d < Dim && ++s[d] > hi[d]) {
            s[d] = lo[d];
            ++d;
        }
        return d < Dim;
    }
};

} // namespace billow
