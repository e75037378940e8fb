//! \brief How the neighbour search covers a periodic box: the dimensions that take nearest
//! images (the cell grid wraps, no ghost copies) and the grid's corners. The driver and the
//! benchmarks take the rule from here, so they search the same way.
#pragma once

#include "core/Box.hpp"
#include "linalg/Vec.hpp"

namespace billow {

//! The shortest periodic box, in search radii, whose neighbour search takes nearest images. A
//! listed pair is under one radius apart at the build, and each particle moves less than half
//! a radius before the next (HydroDriver::refreshNeighbors: 2h + 2 displacement <= radius), so
//! a listed pair stays under two radii apart: in a box longer than four radii its nearest image
//! is, to the end of the list's life, the image that was listed, whether or not it is within a
//! support (the wake-up pass reads pairs outside the supports too).
constexpr double kNearestImageBox = 4.0;

//! The cell grid of a periodic box for search width `width`.
template <int Dim>
struct PeriodicLayout {
    unsigned wrap = 0;    //!< bit d set: dimension d takes nearest images
    kernels::Vec<Dim> lo; //!< grid's lower corner
    kernels::Vec<Dim> hi; //!< grid's upper corner
};

//! The grid over `box` for the dimensions of `wrap`: one period, [0, L), where a dimension
//! wraps; [-width, L + width) where shifted copies one width deep stand for the images.
template <int Dim>
PeriodicLayout<Dim> periodicLayout(const Box<Dim>& box, double width, unsigned wrap) {
    PeriodicLayout<Dim> layout;
    layout.wrap = wrap;
    for (int d = 0; d < Dim; ++d) {
        const bool wraps = (wrap >> d & 1u) != 0;
        layout.lo[d] = wraps ? 0.0 : -width;
        layout.hi[d] = box.length[d] + (wraps ? 0.0 : width);
    }
    return layout;
}

//! The dimensions of `box` at least kNearestImageBox search widths long.
template <int Dim>
unsigned nearestImageDimensions(const Box<Dim>& box, double width) {
    unsigned wrap = 0;
    for (int d = 0; d < Dim; ++d)
        wrap |= box.length[d] >= kNearestImageBox * width ? 1u << d : 0u;
    return wrap;
}

//! The layout the driver searches a periodic box with.
template <int Dim>
PeriodicLayout<Dim> periodicLayout(const Box<Dim>& box, double width) {
    return periodicLayout(box, width, nearestImageDimensions(box, width));
}

} // namespace billow
