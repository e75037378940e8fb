//! \brief Ghost particles: the plan saying which particle each ghost copies, and the copy itself.
//!
//! On one rank every ghost is a periodic image of a local particle, shifted by a multiple of the
//! box length. Under MPI the same plan gains per-rank send and receive lists; passes keep calling
//! updateGhosts() with the fields they read, so schemes never see the difference.
#pragma once

#include "core/Box.hpp"
#include "core/ParticleSet.hpp"

namespace billow {

//! Where each ghost comes from.
template <int Dim>
struct HaloPlan {
    IndexView<> source; //!< local index that ghost g copies
    IndexView<> image;  //!< periodic image code: sum_d (s_d + 1) 3^d with s_d in {-1, 0, 1}
    Index n_ghost = 0;  //!< number of ghosts
    double width = 0.0; //!< halo width the plan was built for
};

//! Builds the periodic-image plan for the local particles of `particles`: every local particle
//! closer than `width` to a periodic face gets one ghost per image it has within `width`.
//! Requires width <= min L_d (checked). Open boxes get an empty plan.
template <int Dim>
HaloPlan<Dim> buildHaloPlan(const ParticleSet<Dim>& particles, const Box<Dim>& box, double width);

//! Sizes the ghost region of `particles` for `plan` and copies `fields` from the sources;
//! positions are shifted by their image's box offset.
template <int Dim>
void updateGhosts(ParticleSet<Dim>& particles, const Box<Dim>& box, const HaloPlan<Dim>& plan,
                  FieldMask fields);

} // namespace billow
