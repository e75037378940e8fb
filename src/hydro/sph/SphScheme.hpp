//! \brief SphScheme<Kernel, Conduction, Viscosity>: OpenGadget3-flavoured SPH (thesis chapter
//! 1.2 and 2.3) as a sequence of passes on the generic driver: the density pass with the h
//! iteration, the velocity-gradient pass of the physical viscosity (chapter 4, when compiled
//! in), the force pass, and the wake-up pass. docs/schemes/sph.md maps each equation to its code;
//! docs/schemes/contract.md says what each member is for and when the driver calls it.
#pragma once

#include "core/Select.hpp"
#include "core/TimeLine.hpp"
#include "hydro/BadParticle.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/SchemeVariant.hpp"
#include "hydro/SharedSteps.hpp"
#include "hydro/SmoothingLengthSolver.hpp"
#include "hydro/sph/SphSteps.hpp"
#include "sph/Density.hpp"
#include "sph/Force.hpp"
#include "viscosity/SphVelocityGradient.hpp"

#include <utility>
#include <vector>

namespace billow {

//! The SPH scheme with smoothing kernel `Kernel`; `Conduction` compiles the artificial
//! conductivity and `Viscosity` the physical viscosity into the passes (and allocates their
//! fields) when true.
template <class Kernel, bool Conduction, bool Viscosity = false>
class SphScheme {
public:
    using KernelType = Kernel;              //!< smoothing kernel
    static constexpr int dim = Kernel::dim; //!< spatial dimension
    //! The compiled variant: SPH, with conduction and physical viscosity as compiled.
    static constexpr SchemeVariant variant{SchemeKind::Sph, Conduction,
                                           kernels::RiemannSolverKind::Hllc, Viscosity};
    //! The force pass needs every j with i inside j's support as well as j inside i's.
    static constexpr NeighborCriterion criterion = NeighborCriterion::Symmetric;
    //! The options its passes read.
    using Params = kernels::SphParams;

    using DensityPass = kernels::SphDensityPass<Kernel, Conduction, MemSpace>; //!< density
    using GradientPass = kernels::SphVelocityGradientPass<Kernel, MemSpace>;   //!< viscosity's G
    using ForcePass = kernels::SphForcePass<Kernel, Conduction, MemSpace, Viscosity>; //!< force

    //! A scheme with the options `params`.
    explicit SphScheme(const Params& params) : _params(params) {}

    //! The options.
    const Params& params() const { return _params; }
    //! The evolved thermal variable: Entropy (A) or InternalEnergy (u).
    Field thermalField() const {
        return _params.entropy() ? Field::Entropy : Field::InternalEnergy;
    }

    //! Fields this scheme allocates: conduction and the Cullen-Dehnen history only when on.
    FieldMask fields() const {
        FieldMask f = kCoreFields | Field::InternalEnergy | Field::Density | Field::Pressure |
                      Field::SoundSpeed | Field::Omega | Field::Acceleration | Field::ThermalRate |
                      Field::KickVelocity | Field::KickThermal | Field::SignalVelocity |
                      Field::TimeStepLimit | Field::StepBegin | Field::StepEnd |
                      Field::VelocityDivergence | Field::PreviousDivergence | Field::VelocityCurl |
                      Field::BalsaraSwitch | Field::ViscosityAlpha;
        if (_params.entropy())
            f = f | Field::Entropy;
        if (Conduction)
            f = f | Field::ConductivityAlpha;
        if (Viscosity)
            f = f | Field::ViscousVelocityGradient | Field::DiffusionTimeStep;
        return f;
    }
    //! Fields the passes read from neighbours, which alone need ghost rows: the union of what
    //! each pass declares.
    FieldMask ghostFields() const {
        const FieldMask viscous = Viscosity ? neighbourFields<GradientPass>() : FieldMask();
        return neighbourFields<DensityPass>() | viscous | neighbourFields<ForcePass>() |
               wakeUpFields<dim>();
    }

    //! Sets the switches' initial values, and the entropic function from u once rho is known.
    void initialise(HydroDriver<dim>& driver) {
        sphInitialSwitches(driver, _params, Conduction);
        const IndexView<> all = allIndices("billow::Sph::all", driver.particles().nLocal());
        // The first density pass sees u: the deck and ICs give energies, not entropies.
        const kernels::Formulation formulation = _params.formulation;
        _params.formulation = kernels::Formulation::Energy;
        density(driver, all, TimeLine{}, 0);
        _params.formulation = formulation;
        if (_params.entropy())
            sphEntropyFromEnergy(driver, all, _params);
        thermodynamics(driver, all);
    }

    //! Density pass over `rows` with the h iteration (Newton-Raphson inside a bisection
    //! bracket); widens the neighbour search and repeats when a root lies beyond it.
    void density(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line,
                 int ti_now) {
        ScopedRegion region("billow::Sph::density");
        // Views are bound for every pass: a widening may reallocate the ghost storage.
        auto make_pass = [&](const HIterationState& state) {
            DensityPass pass;
            pass.params = _params;
            pass.tick = line.tick();
            pass.ti_now = ti_now;
            driver.bind(pass, thermalField());
            pass.iteration = state.forPass<dim>(driver.particles().h);
            return pass;
        };
        solveSmoothingLengths(driver, rows, make_pass, _params.h_max_iterations, _params.neighbours,
                              "billow::Sph::density");
    }

    //! P, c and u of `rows` from the thermal variable and rho.
    void thermodynamics(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        sphThermodynamics(driver, rows, _params);
    }

    //! Force pass over `rows`: accelerations, thermal rates, signal velocities and step limits
    //! (after the velocity gradients of `rows` when the physical viscosity is on).
    void force(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) const {
        if constexpr (Viscosity) {
            GradientPass gradient;
            driver.bind(gradient);
            driver.pass("billow::Sph::velocityGradient", gradient, rows);
        }
        ForcePass pass;
        pass.params = _params;
        pass.tick = line.tick();
        driver.bind(pass);
        driver.pass("billow::Sph::force", pass, rows);
    }

    //! Wakes inactive particles (`rows`) next to active ones with much faster signals or much
    //! shorter steps (eq. 2.21); returns how many were woken.
    int wakeUp(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) const {
        return wakeUpInactive(driver, rows, line, ti_now, factor,
                              _params.steps.neighbour_step_ratio, _params.artificial_viscosity.beta,
                              Kernel::support, true, "billow::Sph::wakeUp");
    }

    //! Predicts rho and h of every local over dt from div v (rho ~ exp(-div v dt), h ~ rho^(-1/d)
    //! as Gadget does), then P, c and u from the drifted thermal variable.
    void predict(HydroDriver<dim>& driver, const IndexView<>& all, double dt) const {
        predictDensityAndH(driver, all, dt);
        thermodynamics(driver, all);
    }

    //! Index of the first particle in `rows` in a bad state and the field's name; -1 if none.
    std::pair<Index, const char*> firstBadState(const HydroDriver<dim>& driver,
                                                const IndexView<>& rows) const {
        return firstBadParticle(driver.particles(), rows, thermalField());
    }

    //! Counters a restart file keeps: none (SPH's state is all in the particles).
    std::vector<long long> restartState() const { return {}; }
    //! Sets the counters of restartState().
    void restoreState(const std::vector<long long>&) {}

private:
    Params _params;
};

} // namespace billow
