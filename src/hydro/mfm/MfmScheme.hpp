//! \brief MfmScheme<Kernel, Riemann>: meshless finite mass (Hopkins 2015; thesis section 1.3
//! and 2.4) as passes on the generic driver: the volume pass inside the h iteration, then the
//! gradient, limiter and flux passes. Particles carry fixed masses, momentum and the specific
//! total energy e = u + v^2 / 2, so the pairwise fluxes conserve both. docs/schemes/mfm.md
//! maps each equation to its code.
#pragma once

#include "hydro/BadParticle.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/PhysicalViscosityModel.hpp"
#include "hydro/SharedSteps.hpp"
#include "hydro/SmoothingLengthSolver.hpp"
#include "integrate/TimeLine.hpp"
#include "io/Params.hpp"
#include "mfm/Flux.hpp"
#include "mfm/Gradients.hpp"
#include "mfm/Reaction.hpp"
#include "mfm/SlopeLimiters.hpp"
#include "riemann/Solvers.hpp"

#include <string>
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
    //! Registry key: the default solver is plain "mfm".
    static constexpr const char* name = std::is_same_v<Riemann, kernels::riemann::HllcSolver>
                                            ? (Viscosity ? "mfm+viscosity" : "mfm")
                                            : (Viscosity ? "mfm+exact+viscosity" : "mfm+exact");
    //! A face exists wherever either particle's kernel reaches the other.
    static constexpr NeighborCriterion criterion = NeighborCriterion::Symmetric;
    //! Each pair's flux is integrated by one owner and answered by reactions() (conservative
    //! block steps); the integrator calls reactions() around its kicks.
    static constexpr bool exchanges_reactions = true;

    //! Reads the options from the resolved deck.
    explicit MfmScheme(const io::RunConfig& c) : _max_iterations(c.hydro.h_max_iterations) {
        auto& p = _params;
        p.eos.gamma = c.scene.gamma;
        p.neighbours = c.hydro.neighbours;
        p.h_tolerance = c.hydro.h_tolerance;
        p.gizmo_limiter = c.mfm.limiter == "gizmo";
        p.beta_min = c.mfm.beta_min;
        p.beta_max = c.mfm.beta_max;
        p.condition_critical = c.mfm.condition_critical;
        p.condition_danger = c.mfm.condition_danger;
        p.courant = c.time.courant;
        p.acceleration_eta = c.time.acceleration_eta;
        p.neighbour_step_ratio = c.time.neighbour_step_ratio;
        p.viscosity = physicalViscosityOf(c);
    }

    //! The options.
    const kernels::MfmParams& params() const { return _params; }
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
    //! Fields the passes read from neighbours, which alone need ghost rows. The volume pass
    //! reads positions and h only, which every ghost has.
    static constexpr FieldMask ghostFields() {
        return kGradientGhosts | kLimiterGhosts | kFluxGhosts | kReactionGhosts | kWakeUpGhosts;
    }

    //! e = u + v^2 / 2 from the initial u, then the first volumes and primitives.
    void initialise(HydroDriver<dim>& driver) {
        auto& p = driver.particles();
        const IndexView<> all = allIndices("billow::Mfm::all", p.nLocal());
        const auto e = p.scalar(Field::TotalEnergy);
        const auto u = p.scalar(Field::InternalEnergy);
        const auto v = p.v;
        forEachIndex(
            "billow::Mfm::totalEnergy", all, KOKKOS_LAMBDA(const Index i) {
                double v2 = 0.0;
                for (int d = 0; d < dim; ++d)
                    v2 += v(i, d) * v(i, d);
                e(i) = u(i) + 0.5 * v2;
            });
        density(driver, all, TimeLine{}, 0);
        thermodynamics(driver, all);
    }

    //! Volume pass over `rows` inside the h iteration: rho_i, B_i and the condition number.
    void density(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine&, int) {
        ScopedRegion region("billow::Mfm::volume");
        auto& p = driver.particles();
        auto make_pass = [&](const HIterationState& state) {
            kernels::MfmVolumePass<Kernel, MemSpace> pass;
            pass.params = _params;
            pass.m = p.m;
            pass.h = p.h;
            pass.iteration = state.forPass<dim>(p.h);
            pass.rho = p.single(Field::Density);
            pass.condition = p.single(Field::ConditionNumber);
            pass.B = p.singleTensor(Field::GradientMatrix);
            return pass;
        };
        solveSmoothingLengths(driver, rows, make_pass, FieldMask(), _max_iterations,
                              _params.neighbours, "billow::Mfm::volume");
    }

    //! u = e - v^2 / 2 (floored at energy_floor e), P and c of `rows`.
    void thermodynamics(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        auto& p = driver.particles();
        const auto rho = p.single(Field::Density);
        const auto P = p.single(Field::Pressure);
        const auto c = p.single(Field::SoundSpeed);
        const auto u = p.scalar(Field::InternalEnergy);
        const auto e = p.scalar(Field::TotalEnergy);
        const auto v = p.v;
        const auto eos = _params.eos;
        const double floor = _params.energy_floor;
        forEachIndex(
            "billow::Mfm::thermodynamics", rows, KOKKOS_LAMBDA(const Index i) {
                double v2 = 0.0;
                for (int d = 0; d < dim; ++d)
                    v2 += v(i, d) * v(i, d);
                const double u_min = floor * e(i);
                const double u_i = e(i) - 0.5 * v2;
                u(i) = u_i > u_min ? u_i : u_min;
                P(i) = eos.pressureFromEnergy(rho(i), u(i));
                c(i) = eos.soundSpeed(rho(i), P(i));
            });
        ExecSpace().fence();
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
        auto& p = driver.particles();
        kernels::MfmGradientPass<Kernel, MemSpace> pass;
        pass.m = p.m;
        pass.h = p.h;
        pass.rho = p.single(Field::Density);
        pass.P = p.single(Field::Pressure);
        pass.v = p.v;
        pass.B = p.singleTensor(Field::GradientMatrix);
        pass.grad_rho = p.singleVector(Field::DensityGradient);
        pass.grad_P = p.singleVector(Field::PressureGradient);
        pass.grad_v = p.singleTensor(Field::VelocityGradient);
        pass.div = p.single(Field::VelocityDivergence);
        driver.pass("billow::Mfm::gradients", kGradientGhosts, pass, rows);
    }

    //! The slope limiter of `mfm.limiter` on the gradients of `rows` (eq. 2.22-2.26).
    void limitGradients(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        auto& p = driver.particles();
        kernels::MfmLimiterPass<Kernel, MemSpace> pass;
        pass.params = _params;
        pass.h = p.h;
        pass.rho = p.single(Field::Density);
        pass.P = p.single(Field::Pressure);
        pass.v = p.v;
        pass.condition = p.single(Field::ConditionNumber);
        pass.grad_rho = p.singleVector(Field::DensityGradient);
        pass.grad_P = p.singleVector(Field::PressureGradient);
        pass.grad_v = p.singleTensor(Field::VelocityGradient);
        driver.pass("billow::Mfm::limiter", kLimiterGhosts, pass, rows);
    }

    //! Riemann fluxes through every face of `rows` (eq. 1.86) and their step limits; tags
    //! `rows` as covered by this evaluation, for the reactions.
    void fluxes(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) {
        ++_evaluation;
        if (_params.gizmo_limiter)
            fluxesWith<true>(driver, rows, line);
        else
            fluxesWith<false>(driver, rows, line);
    }

    //! fluxes, with or without GIZMO's pairwise limiter.
    template <bool Pairwise>
    void fluxesWith(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) {
        auto& p = driver.particles();
        kernels::MfmFluxPass<Kernel, Riemann, MemSpace, Viscosity, Pairwise> pass;
        pass.face = face<Pairwise>(p);
        pass.tick = line.tick();
        pass.evaluation = _evaluation;
        pass.c = p.single(Field::SoundSpeed);
        pass.step_begin = p.integer(Field::StepBegin);
        pass.step_end = p.integer(Field::StepEnd);
        pass.acceleration = p.vector(Field::Acceleration);
        pass.rate = p.scalar(Field::ThermalRate);
        pass.signal = p.single(Field::SignalVelocity);
        pass.dt_limit = p.scalar(Field::TimeStepLimit);
        pass.evaluated_at = p.integer(Field::EvaluatedAt);
        pass.evaluated_step = p.integer(Field::EvaluatedStep);
        if constexpr (Viscosity)
            pass.dt_diffusion = p.scalar(Field::DiffusionTimeStep);
        driver.pass("billow::Mfm::flux", kFluxGhosts, pass, rows);
    }

    //! The partners' side of the last flux evaluation (kernels/mfm/Reaction.hpp): impulses for
    //! the owners' closing and/or opening half steps. Call on the state the fluxes saw, after
    //! the owners' new steps are chosen. The closing impulses are added to v, e and their
    //! kicked values now, before the closing kicks; the opening ones by applyOpeningReactions
    //! after the opening kicks.
    void reactions(HydroDriver<dim>& driver, const TimeLine& line, int ti_now, bool closing,
                   bool opening) const {
        if (_params.gizmo_limiter)
            reactionsWith<true>(driver, line, ti_now, closing, opening);
        else
            reactionsWith<false>(driver, line, ti_now, closing, opening);
    }

    //! reactions, with or without GIZMO's pairwise limiter (as the fluxes had it).
    template <bool Pairwise>
    void reactionsWith(HydroDriver<dim>& driver, const TimeLine& line, int ti_now, bool closing,
                       bool opening) const {
        auto& p = driver.particles();
        kernels::MfmReactionPass<Kernel, Riemann, MemSpace, Viscosity, Pairwise> pass;
        pass.face = face<Pairwise>(p);
        pass.tick = line.tick();
        pass.ti_now = ti_now;
        pass.evaluation = _evaluation;
        pass.closing = closing;
        pass.opening = opening;
        pass.evaluated_at = p.integer(Field::EvaluatedAt);
        pass.evaluated_step = p.integer(Field::EvaluatedStep);
        pass.step_end = p.integer(Field::StepEnd);
        pass.closing_p = p.vector(Field::ClosingImpulse);
        pass.closing_E = p.scalar(Field::ClosingEnergy);
        pass.opening_p = p.vector(Field::OpeningImpulse);
        pass.opening_E = p.scalar(Field::OpeningEnergy);
        driver.pass("billow::Mfm::reactions", kReactionGhosts, pass);
        if (closing)
            addImpulses(driver, Field::ClosingImpulse, Field::ClosingEnergy, -1);
    }

    //! Adds the opening reactions to the kicked v and e of everyone, and to the v and e of the
    //! particles mid-step (the active ones' v and e are the synchronised state at ti_now).
    void applyOpeningReactions(HydroDriver<dim>& driver, int ti_now) const {
        addImpulses(driver, Field::OpeningImpulse, Field::OpeningEnergy, ti_now);
    }

    //! v_kick += dp / m and e_kick += dE / m for every local; also v and e, except for
    //! particles whose step begins at `skip_begin` (-1: none skipped).
    void addImpulses(HydroDriver<dim>& driver, Field momentum, Field energy, int skip_begin) const {
        auto& p = driver.particles();
        const auto m = p.m;
        const auto v = p.v;
        const auto v_kick = p.vector(Field::KickVelocity);
        const auto e = p.scalar(Field::TotalEnergy);
        const auto e_kick = p.scalar(Field::KickThermal);
        const auto step_begin = p.integer(Field::StepBegin);
        const auto dp = p.vector(momentum);
        const auto dE = p.scalar(energy);
        Kokkos::parallel_for(
            "billow::Mfm::addImpulses", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()),
            KOKKOS_LAMBDA(const Index q) {
                const bool mid_step = step_begin(q) != skip_begin;
                for (int d = 0; d < dim; ++d) {
                    const double dv = dp(q, d) / m(q);
                    v_kick(q, d) += dv;
                    if (mid_step)
                        v(q, d) += dv;
                }
                e_kick(q) += dE(q) / m(q);
                if (mid_step)
                    e(q) += dE(q) / m(q);
            });
        ExecSpace().fence();
    }

    //! The pair arithmetic's views of the current particle storage.
    template <bool Pairwise>
    kernels::MfmFace<Kernel, Riemann, MemSpace, Viscosity, Pairwise>
    face(const ParticleSet<dim>& p) const {
        kernels::MfmFace<Kernel, Riemann, MemSpace, Viscosity, Pairwise> f;
        f.params = _params;
        f.m = p.m;
        f.h = p.h;
        f.rho = p.single(Field::Density);
        f.P = p.single(Field::Pressure);
        f.v = p.v;
        f.grad_rho = p.singleVector(Field::DensityGradient);
        f.grad_P = p.singleVector(Field::PressureGradient);
        f.B = p.singleTensor(Field::GradientMatrix);
        f.grad_v = p.singleTensor(Field::VelocityGradient);
        f.id = p.id;
        return f;
    }

    //! Wakes inactive particles (`rows`) next to active ones with much faster signals or much
    //! shorter steps (eq. 2.21, with the MFM signal velocity, beta = 1); returns how many.
    int wakeUp(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) const {
        // The woken particle keeps its opening kick: its partners received their reactions for
        // that kick already, so redoing it would break conservation. The kick is small: the
        // particle was asleep in quiet gas.
        return wakeUpInactive(driver, rows, line, ti_now, factor, _params.neighbour_step_ratio, 1.0,
                              Kernel::support, false, "billow::Mfm::wakeUp");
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
    // Fields every face computation reads from ghosts.
    static constexpr FieldMask kFaceGhosts =
        FieldBit::Mass | FieldBit::Id | FieldBit::SmoothingLength | FieldBit::Velocity |
        Field::Density | Field::Pressure | Field::DensityGradient | Field::PressureGradient |
        Field::GradientMatrix | Field::VelocityGradient;
    static constexpr FieldMask kGradientGhosts =
        FieldBit::Velocity | Field::Density | Field::Pressure;
    static constexpr FieldMask kLimiterGhosts =
        FieldBit::SmoothingLength | FieldBit::Velocity | Field::Density | Field::Pressure;
    static constexpr FieldMask kFluxGhosts =
        kFaceGhosts | Field::SoundSpeed | Field::StepBegin | Field::StepEnd;
    static constexpr FieldMask kReactionGhosts =
        kFaceGhosts | Field::EvaluatedAt | Field::EvaluatedStep | Field::StepEnd;

    kernels::MfmParams _params;
    int _max_iterations;
    int _evaluation = 0; // flux evaluations so far: tags which particles the last one covered
};

} // namespace billow
