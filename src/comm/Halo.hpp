//! \brief Ghost particles: the plan saying which particle each ghost copies, and the copy itself.
//!
//! A ghost is a copy of a particle that some local particle may interact with: a periodic image
//! of one of this rank's own particles, or (under MPI) a particle of another rank, possibly
//! shifted by a box length too. Along the dimensions where the neighbour search takes nearest
//! images itself (a periodic box long enough: CellGrid's wrapping dimensions) no copy is
//! shifted, and a rank's own particles need none. The plan is built once per neighbour-list build,
//! from the ranks' domains; passes call updateGhosts() with the fields they read and reuse it.
//! Ghosts are stored after the locals in the order of their source rank, then of the sender's
//! local index and image, so the layout is deterministic. With one rank the copies stay on the
//! device and nothing is communicated.
#pragma once

#include "comm/Communicator.hpp"
#include "comm/Decomposition.hpp"
#include "core/Box.hpp"
#include "core/ParticleSet.hpp"

#include <vector>

namespace billow {

//! Which copies this rank sends, and how many ghosts it receives from each rank.
template <int Dim>
struct HaloPlan {
    IndexView<> source; //!< local index each sent copy is made from, grouped by destination
    IndexView<> image;  //!< periodic image code: sum_d (s_d + 1) 3^d with s_d in {-1, 0, 1}
    std::vector<std::size_t> send_counts; //!< copies sent to each rank (own images included)
    std::vector<std::size_t> recv_counts; //!< ghosts received from each rank
    Index n_ghost = 0;                    //!< number of ghosts
    double width = 0.0;                   //!< halo width the plan was built for
    const Communicator* comm = nullptr;   //!< the ranks (null: one rank)
};

//! The part of a plan that a pass over some rows reads: only the ghosts in those rows'
//! neighbour lists (under block steps, those of the active particles), requested from their
//! senders. Other ghosts keep their last values, which no row of the pass reads.
struct HaloSubset {
    IndexView<> source; //!< local index each sent copy is made from, grouped by destination
    IndexView<> image;  //!< image code of each sent copy
    IndexView<> slot;   //!< ghost index (0 = first after the locals) of each row received
    std::vector<std::size_t> send_counts; //!< copies sent to each rank
    std::vector<std::size_t> recv_counts; //!< rows received from each rank
};

//! Builds the plan for the local particles of `particles`: every image (periodic shifts by 0
//! or +-1 box lengths per dimension) of a local that lies within `width` of a rank's domain
//! (per dimension) is sent to that rank, except a particle's identity image to its own rank.
//! Along a dimension d of a periodic box with bit d of `nearest_images` set, the neighbour
//! search takes nearest images itself (CellGrid's wrapping dimensions): there the images are
//! not copies, and a particle any of whose images is near goes once, unshifted. So a single
//! rank whose box wraps in every dimension has no ghosts. Locals may lie outside their own
//! domain (drift since the last migration): the width grows by the largest such distance.
//! Requires width <= min L_d in a periodic box (checked).
template <int Dim>
HaloPlan<Dim> buildHaloPlan(const ParticleSet<Dim>& particles, const Box<Dim>& box, double width,
                            const Decomposition<Dim>& domains, const Communicator& comm,
                            unsigned nearest_images = 0);

//! The plan of a single rank (the whole box is its domain).
template <int Dim>
HaloPlan<Dim> buildHaloPlan(const ParticleSet<Dim>& particles, const Box<Dim>& box, double width,
                            unsigned nearest_images = 0) {
    return buildHaloPlan(particles, box, width, Decomposition<Dim>(), Communicator::self(),
                         nearest_images);
}

//! Sizes the ghost region of `particles` for `plan` and copies `fields` from the sources;
//! positions are shifted by their image's box offset.
template <int Dim>
void updateGhosts(ParticleSet<Dim>& particles, const Box<Dim>& box, const HaloPlan<Dim>& plan,
                  FieldMask fields);

//! The subset of a multi-rank `plan` for the ghosts flagged in `needed` (one flag per ghost,
//! non-zero where a row of the pass has it as a neighbour): each rank asks each sender for its
//! flagged ghosts. Collective.
template <int Dim>
HaloSubset haloSubset(const HaloPlan<Dim>& plan, const Kokkos::View<const int*, MemSpace>& needed);

//! updateGhosts for the ghosts of `subset` only (the ghost region must be sized for `plan`
//! already, by a full update since the plan was built). Collective.
template <int Dim>
void updateGhosts(ParticleSet<Dim>& particles, const Box<Dim>& box, const HaloPlan<Dim>& plan,
                  FieldMask fields, const HaloSubset& subset);

} // namespace billow
