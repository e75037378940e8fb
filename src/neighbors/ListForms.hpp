//! \brief Which pairs a neighbour list holds and how it keeps them: the criterion a scheme needs
//! and the storage form the deck chooses (hydro.neighbour_list).
#pragma once

namespace billow {

//! Which pairs a list holds, given a search radius R per particle.
enum class NeighborCriterion {
    Gather,   //!< r_ij < R_i (density-like passes: i's own support)
    Symmetric //!< r_ij < max(R_i, R_j) (force-like passes: either support)
};

//! How a list keeps its rows (deck key hydro.neighbour_list).
enum class NeighborStorage {
    Indices, //!< 32-bit indices in compressed rows: the faster pair loops on CPUs
    Bits,    //!< a bit per stencil candidate: a list of ~1/7 the bytes, slower pair loops
    Cells    //!< no rows, candidates tested at each traversal: the least memory, slower loops
};

} // namespace billow
