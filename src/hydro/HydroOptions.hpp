//! \brief The deck's `hydro` section: scheme, kernel, neighbour number and search.
#pragma once

#include "hydro/SchemeVariant.hpp"
#include "neighbors/ListForms.hpp"
#include "sph/SphParams.hpp"

#include <string>

namespace billow {

//! `hydro:` the scheme, its smoothing kernel and the neighbour search.
struct HydroOptions {
    SchemeKind scheme = SchemeKind::Sph;                       //!< sph | mfm
    std::string kernel = "wendland_c6";                        //!< a name of the kernel list
    double neighbours = 295.0;                                 //!< target number inside 2h
    double search_skin = 0.1;                                  //!< relative margin on the radius
    NeighborStorage neighbour_list = NeighborStorage::Indices; //!< indices | bits | cells
    kernels::Formulation formulation = kernels::Formulation::Entropy; //!< SPH: entropy | energy
    double h_tolerance = 1e-4; //!< relative tolerance on N_ngb
    int h_max_iterations = 50; //!< h iterations before giving up
};

} // namespace billow
