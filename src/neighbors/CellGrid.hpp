//! \brief Uniform grid of cells for the neighbour search, sized from the largest search radius.
#pragma once

#include "Macros.hpp"
#include "linalg/Vec.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace billow {

//! Cell geometry over [lo, hi) per dimension. Positions outside are clamped to the edge cells;
//! clamping never increases a distance in cell units, so every pair closer than the search
//! radius R lies within `reach[d]` cells of each other along d.
template <int Dim>
struct CellGrid {
    kernels::Vec<Dim> lo;       //!< lower corner
    kernels::Vec<Dim> inv_size; //!< 1 / cell edge per dimension
    int n[Dim];                 //!< cells per dimension
    int reach[Dim];             //!< stencil half-width in cells: ceil(R / cell edge)

    //! Grid over [lo, hi) for search radius `radius`, with cells about radius / `per_radius`
    //! wide (smaller cells trim the stencil volume: (2 + 1/k)^d R^d instead of 27 R^3 at k = 1)
    //! and at most `max_cells` cells.
    static CellGrid make(const kernels::Vec<Dim>& lo, const kernels::Vec<Dim>& hi, double radius,
                         long max_cells, int per_radius = 2) {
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

    //! Linear cell index from per-dimension coordinates (x fastest).
    KOKKOS_INLINE_FUNCTION int linear(const int* c) const {
        int k = c[Dim - 1];
        for (int d = Dim - 2; d >= 0; --d)
            k = k * n[d] + c[d];
        return k;
    }
};

//! The stencil of a cell as its x-rows: the cells within `reach` of it along each dimension,
//! clipped at the grid's edges (so no cell is visited twice). Cells are stored x-fastest, so
//! each x-row is one contiguous range of the cell order. Rows come in CellGrid::linear order.
template <int Dim>
struct StencilRows {
    int lo[Dim], hi[Dim]; //!< the stencil's cell box, inclusive
    int s[Dim];           //!< the current row (s[0] = lo[0])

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
    //! The cells within reach of `c`, clipped at the grid's edges; the first row.
    KOKKOS_INLINE_FUNCTION void clip(const CellGrid<Dim>& grid, const int* c) {
        for (int d = 0; d < Dim; ++d) {
            lo[d] = c[d] - grid.reach[d] > 0 ? c[d] - grid.reach[d] : 0;
            hi[d] = c[d] + grid.reach[d] < grid.n[d] ? c[d] + grid.reach[d] : grid.n[d] - 1;
            s[d] = lo[d];
        }
    }
    //! Linear index of the current row's first cell.
    KOKKOS_INLINE_FUNCTION int firstCell(const CellGrid<Dim>& grid) const { return grid.linear(s); }
    //! Cells in each row.
    KOKKOS_INLINE_FUNCTION int rowCells() const { return hi[0] - lo[0] + 1; }
    //! Moves to the next row (an odometer over dimensions 1..Dim-1); false past the last.
    KOKKOS_INLINE_FUNCTION bool next() {
        int d = 1;
        while (d < Dim && ++s[d] > hi[d]) {
            s[d] = lo[d];
            ++d;
        }
        return d < Dim;
    }
};

} // namespace billow
