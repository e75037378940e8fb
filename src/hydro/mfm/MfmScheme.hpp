//! \brief MfmScheme<Kernel, Riemann>: meshless finite mass (Hopkins 2015; thesis section 1.3
//! and 2.4) as passes on the generic driver: the volume pass inside the h iteration, then the
//! gradient, limiter and flux passes. Particles carry fixed masses, momentum and the specific
//! total energy e = u + v^2 / 2, so the pairwise fluxes conserve both. docs/schemes/mfm.md
//! maps each equation to its code; docs/schemes/contract.md says what each member is for and
//! when the driver calls it.
#pragma once

#include "core/Select.hpp"
#include "core/TimeLine.hpp"
#include "hydro/BadParticle.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/SchemeVariant.hpp"
#include "hydro/SharedSteps.hpp"
#include "hydro/SmoothingLengthSolver.hpp"
#include "hydro/mfm/MfmSteps.hpp"
#include "mfm/Flux.hpp"
#include "mfm/Gradients.hpp"
#include "mfm/Reaction.hpp"
#include "mfm/SlopeLimiters.hpp"
#include "riemann/Solvers.hpp"

#include <type_traits>
#include <utility>
#include <vector>

namespace billow {

//! The MFM scheme with smoothing kernel `Kernel` and face Riemann solver `Riemann`
//! (kernels::riemann::HllcSolver or ExactSolver); `Viscosity` compiles the physical viscosity's
//! face fluxes in.
template <class Kernel, class Riemann, bool Viscosity = false>
class MfmScheme {
public:
    using KernelType = Kernel;              //!< smoothing kernel
    static constexpr int dim = Kernel::dim; //!< spatial dimension
    //! The compiled variant: MFM with its Riemann solver and physical viscosity as compiled.
    static constexpr SchemeVariant variant{SchemeKind::Mfm, false,
                                           std::is_same_v<Riemann, kernels::riemann::ExactSolver>
                                               ? kernels::RiemannSolverKind::Exact
                                               : kernels::RiemannSolverKind::Hllc,
                                           Viscosity};
    //! A face exists wherever either particle's kernel reaches the other.
    static constexpr NeighborCriterion criterion = NeighborCriterion::Symmetric;
    //! Each pair's flux is integrated by one owner and answered by reactions() (conservative
    //! block steps); the integrator calls reactions() around its kicks.
    static constexpr bool exchanges_reactions = true;
    //! The options its passes read.
    using Params = kernels::MfmParams;

    using VolumePass = kernels::MfmVolumePass<Kernel, MemSpace>;     //!< rho, B, condition
    using GradientPass = kernels::MfmGradientPass<Kernel, MemSpace>; //!< least-squares gradients
    using LimiterPass = kernels::MfmLimiterPass<Kernel, MemSpace>;   //!< slope limiter
    //! The flux pass, with or without GIZMO's pairwise limiter.
    template <bool Pairwise>
    using FluxPass = kernels::MfmFluxPass<Kernel, Riemann, MemSpace, Viscosity, Pairwise>;
    //! The partners' side of a flux evaluation.
    template <bool Pairwise>
    using ReactionPass = kernels::MfmReactionPass<Kernel, Riemann, MemSpace, Viscosity, Pairwise>;

    //! A scheme with the options `params`.
    explicit MfmScheme(const Params& params) : _params(params) {}

    //! The options.
    const Params& params() const { return _params; }
    //! The evolved thermal variable: the specific total energy.
    Field thermalField() const { return Field::TotalEnergy; }

    //! Fields this scheme allocates.
    FieldMask fields() const {
        const FieldMask viscous = Viscosity ? FieldMask(Field::DiffusionTimeStep) : FieldMask();
        return viscous | kCoreFields | Field::InternalEnergy | Field::TotalEnergy | Field::Density |
               Field::Pressure | Field::SoundSpeed | Field::Acceleration | Field::ThermalRate |
               Field::KickVelocity | Field::KickThermal | Field::SignalVelocity |
               Field::TimeStepLimit | Field::StepBegin | Field::StepEnd |
               Field::VelocityDivergence | Field::PreviousDivergence | Field::GradientMatrix |
               Field::ConditionNumber | Field::DensityGradient | Field::PressureGradient |
               Field::VelocityGradient | Field::EvaluatedAt | Field::EvaluatedStep |
               Field::ClosingImpulse | Field::ClosingEnergy | Field::OpeningImpulse |
               Field::OpeningEnergy;
    }
    //! Fields the passes read from neighbours, which alone need ghost rows: the union of what
    //! each pass declares (the volume pass reads positions and h only, which every ghost has).
    FieldMask ghostFields() const {
        return neighbourFields<VolumePass>() | neighbourFields<GradientPass>() |
               neighbourFields<LimiterPass>() | neighbourFields<FluxPass<false>>() |
               neighbourFields<FluxPass<true>>() | neighbourFields<ReactionPass<false>>() |
               neighbourFields<ReactionPass<true>>() | wakeUpFields<dim>();
    }

    //! e = u + v^2 / 2 from the initial u, then the first volumes and primitives.
    void initialise(HydroDriver<dim>& driver) {
        const IndexView<> all = allIndices("billow::Mfm::all", driver.particles().nLocal());
        mfmTotalEnergy(driver, all);
        density(driver, all, TimeLine{}, 0);
        thermodynamics(driver, all);
    }

    //! Volume pass over `rows` inside the h iteration: rho_i, B_i and the condition number.
    void density(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine&, int) {
        ScopedRegion region("billow::Mfm::volume");
        auto make_pass = [&](const HIterationState& state) {
            VolumePass pass;
            pass.params = _params;
            driver.bind(pass);
            pass.iteration = state.forPass<dim>(driver.particles().h);
            return pass;
        };
        solveSmoothingLengths(driver, rows, make_pass, _params.h_max_iterations, _params.neighbours,
                              "billow::Mfm::volume");
    }

    //! u = e - v^2 / 2 (floored at energy_floor e), P and c of `rows`.
    void thermodynamics(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        mfmThermodynamics(driver, rows, _params);
    }

    //! Gradient, limiter and flux passes over `rows`: accelerations, de/dt, signal velocities
    //! and step limits.
    void force(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) {
        gradients(driver, rows);
        limitGradients(driver, rows);
        fluxes(driver, rows, line);
    }

    //! Least-squares gradients of rho, P and v over `rows` (eq. 1.78-1.79), and div v.
    void gradients(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        GradientPass pass;
        driver.bind(pass);
        driver.pass("billow::Mfm::gradients", pass, rows);
    }

    //! The slope limiter of `mfm.limiter` on the gradients of `rows` (eq. 2.22-2.26).
    void limitGradients(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        LimiterPass pass;
        pass.params = _params;
        driver.bind(pass);
        driver.pass("billow::Mfm::limiter", pass, rows);
    }

    //! Riemann fluxes through every face of `rows` (eq. 1.86) and their step limits; tags
    //! `rows` as covered by this evaluation, for the reactions.
    void fluxes(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) {
        ++_evaluation;
        if (_params.gizmoLimiter())
            fluxesWith<true>(driver, rows, line);
        else
            fluxesWith<false>(driver, rows, line);
    }

    //! fluxes, with or without GIZMO's pairwise limiter.
    template <bool Pairwise>
    void fluxesWith(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) {
        FluxPass<Pairwise> pass;
        pass.face.params = _params;
        pass.tick = line.tick();
        pass.evaluation = _evaluation;
        driver.bind(pass);
        driver.pass("billow::Mfm::flux", pass, rows);
    }

    //! The partners' side of the last flux evaluation (kernels/mfm/Reaction.hpp): impulses for
    //! the owners' closing and/or opening half steps. Call on the state the fluxes saw, after
    //! the owners' new steps are chosen. The closing impulses are added to v, e and their
    //! kicked values now, before the closing kicks; the opening ones by applyOpeningReactions
    //! after the opening kicks.
    void reactions(HydroDriver<dim>& driver, const TimeLine& line, int ti_now, bool closing,
                   bool opening) const {
        if (_params.gizmoLimiter())
            reactionsWith<true>(driver, line, ti_now, closing, opening);
        else
            reactionsWith<false>(driver, line, ti_now, closing, opening);
    }

    //! reactions, with or without GIZMO's pairwise limiter (as the fluxes had it).
    template <bool Pairwise>
    void reactionsWith(HydroDriver<dim>& driver, const TimeLine& line, int ti_now, bool closing,
                       bool opening) const {
        ReactionPass<Pairwise> pass;
        pass.face.params = _params;
        pass.tick = line.tick();
        pass.ti_now = ti_now;
        pass.evaluation = _evaluation;
        pass.closing = closing;
        pass.opening = opening;
        driver.bind(pass);
        driver.pass("billow::Mfm::reactions", pass);
        if (closing)
            addImpulses(driver, Field::ClosingImpulse, Field::ClosingEnergy, -1);
    }

    //! Adds the opening reactions to the kicked v and e of everyone, and to the v and e of the
    //! particles mid-step (the active ones' v and e are the synchronised state at ti_now).
    void applyOpeningReactions(HydroDriver<dim>& driver, int ti_now) const {
        addImpulses(driver, Field::OpeningImpulse, Field::OpeningEnergy, ti_now);
    }

    //! Wakes inactive particles (`rows`) next to active ones with much faster signals or much
    //! shorter steps (eq. 2.21, with the MFM signal velocity, beta = 1); returns how many.
    int wakeUp(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) const {
        // The woken particle keeps its opening kick: its partners received their reactions for
        // that kick already, so redoing it would break conservation. The kick is small: the
        // particle was asleep in quiet gas.
        return wakeUpInactive(driver, rows, line, ti_now, factor,
                              _params.steps.neighbour_step_ratio, 1.0, Kernel::support, false,
                              "billow::Mfm::wakeUp");
    }

    //! Predicts rho and h of every local over dt from div v, as SPH does, then u, P and c from
    //! the drifted e and v.
    void predict(HydroDriver<dim>& driver, const IndexView<>& all, double dt) const {
        predictDensityAndH(driver, all, dt);
        thermodynamics(driver, all);
    }

    //! Counters a restart file keeps: the flux evaluations so far (they tag which particles an
    //! evaluation covered).
    std::vector<long long> restartState() const { return {_evaluation}; }
    //! Sets the counters of restartState().
    void restoreState(const std::vector<long long>& s) {
        _evaluation = s.empty() ? 0 : static_cast<int>(s[0]);
    }

    //! Index of the first particle in `rows` in a bad state and the field's name; -1 if none.
    std::pair<Index, const char*> firstBadState(const HydroDriver<dim>& driver,
                                                const IndexView<>& rows) const {
        return firstBadParticle(driver.particles(), rows, thermalField());
    }

private:
    Params _params;
    int _evaluation = 0; // flux evaluations so far: tags which particles the last one covered
};

} // namespace billow
