//! \brief What a run checks of its state as it goes: the totals of the conserved quantities
//! (diagnostics.csv) and the SPH density against the box mean (the closing report).
#pragma once

#include "comm/Communicator.hpp"
#include "core/Box.hpp"
#include "core/ParticleSet.hpp"

#include <array>
#include <string>

namespace billow::analysis {

//! Global totals of the conserved quantities (deterministic sums).
struct Totals {
    double mass = 0.0;                //!< sum m
    double kinetic = 0.0;             //!< sum m v^2 / 2
    double internal = 0.0;            //!< sum m u
    std::array<double, 3> momentum{}; //!< sum m v (unused components zero)
};

//! Mass, energies and momentum of the locals of all ranks (summed per rank, then in rank
//! order: the same bits on every thread and rank count). Collective.
template <int Dim>
Totals totals(const ParticleSet<Dim>& particles, const Communicator& comm);

//! The mass-weighted mean and the range of the density against the box mean M/V, as a line of
//! the closing report; empty without a Density field. Collective.
template <int Dim>
std::string densitySummary(const ParticleSet<Dim>& particles, const Box<Dim>& box,
                           const Communicator& comm);

} // namespace billow::analysis
