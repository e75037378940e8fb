//! \brief Which rank owns which particles: the domains (recursive bisection weighted by pair
//! work), bisected again when the work is out of balance, and the migration of the locals to
//! their owners.
#pragma once

#include "comm/Communicator.hpp"
#include "comm/Decomposition.hpp"
#include "core/Box.hpp"
#include "core/ParticleSet.hpp"

#include <array>

namespace billow {

//! The corners of the bounding box of the first `n` positions of `x` on all ranks. Collective.
template <int Dim>
std::array<kernels::Vec<Dim>, 2> boundingBox(const VectorView<Dim>& x, Index n,
                                             const Communicator& comm);

//! The ranks' domains over a run.
template <int Dim>
class Domains {
public:
    //! Domains for the ranks of `comm`, bisected again when the heaviest rank's work exceeds
    //! `options.imbalance` times the mean.
    Domains(const Communicator& comm, const ParallelOptions& options)
        : _comm(comm), _imbalance(options.imbalance) {}

    //! Bisects the domains again if the locals' `weight` (one per local) is out of balance
    //! or they were never cut, then moves each local to the rank that owns its position.
    //! Collective.
    void distribute(ParticleSet<Dim>& particles, const ScalarView<>& weight, const Box<Dim>& box);
    //! The current domains.
    const Decomposition<Dim>& decomposition() const { return _decomposition; }

private:
    const Communicator& _comm;
    double _imbalance;
    Decomposition<Dim> _decomposition;
    bool _decomposed = false;
};

} // namespace billow
