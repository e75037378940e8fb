//! \brief One compiled configuration as the run loop sees it: the particles, their scheme and
//! their integrator behind a small virtual interface, so that the run loop, snapshots,
//! restarts and analysis (src/app/Simulation.cpp) are compiled once.
#pragma once

#include "analysis/Totals.hpp"
#include "comm/Communicator.hpp"
#include "core/ParticleData.hpp"
#include "hydro/SchemeSteps.hpp"
#include "integrate/KickDriftKick.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace billow {

struct RunOptions;

//! The state of a run and its step, whatever its scheme, kernel and dimension.
class Stepper {
public:
    virtual ~Stepper() = default;

    //! "sph+conduction scheme, wendland_c6 kernel, 3D, N particles[ on R ranks]".
    virtual std::string describe() const = 0;
    //! The ranks.
    virtual const Communicator& comm() const = 0;
    //! Particles on all ranks.
    virtual long long nGlobal() const = 0;

    //! Starts a segment [t, t_next] (the first one evaluates every particle).
    virtual void beginSegment(double t, double t_next) = 0;
    //! One step; returns whether the segment's end was reached.
    virtual bool step() = 0;
    //! Current simulated time.
    virtual double time() const = 0;
    //! Counters of the last step.
    virtual const StepReport& report() const = 0;

    //! The locals on the host in the snapshot layout; a `checkpoint` keeps positions unwrapped
    //! and adds the neighbour list's state.
    virtual ParticleData toHost(double t, bool checkpoint) const = 0;
    //! The time loop's and the scheme's state a restart file keeps.
    virtual TimeLoopState loopState() const = 0;
    //! The scheme's counters a restart file keeps.
    virtual std::vector<long long> schemeCounters() const = 0;
    //! Continues from a restart file: `share` is this rank's share of its rows (sorted by ID,
    //! ascending across ranks); `source` names the file in errors. Collective.
    virtual void restore(const ParticleData& share, const TimeLoopState& loop,
                         const std::vector<long long>& counters, const std::string& source) = 0;

    //! Totals of the conserved quantities. Collective.
    virtual analysis::Totals totals() const = 0;
    //! The closing report's density line ("" without a density). Collective.
    virtual std::string densitySummary() const = 0;
    //! Bytes of this rank's particle fields, list and halo.
    virtual std::size_t residentBytes() const = 0;
    //! Ghost rows the passes received from other ranks, and what full exchanges would move.
    virtual std::array<std::size_t, 2> ghostRows() const = 0;
};

//! The stepper of a compiled `scheme` for this rank's share `ics` of the initial particles,
//! with the deck's `options`. Throws InputError when the initial support exceeds a periodic
//! box (naming `deck`).
std::unique_ptr<Stepper> makeStepper(AnyScheme scheme, const RunOptions& options,
                                     const ParticleData& ics, const std::string& deck);

} // namespace billow
