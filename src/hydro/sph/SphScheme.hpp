//! \brief SphScheme<Kernel, Conduction, Viscosity>: OpenGadget3-flavoured SPH (thesis chapter
//! 1.2 and 2.3) as a sequence of passes on the generic driver: the density pass with the h
//! iteration, the velocity-gradient pass of the physical viscosity (chapter 4, when compiled
//! in), the force pass, and the wake-up pass. docs/schemes/sph.md maps each equation to its code.
#pragma once

#include "core/BadStateError.hpp"
#include "core/Select.hpp"
#include "hydro/BadParticle.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/PhysicalViscosityModel.hpp"
#include "hydro/SharedSteps.hpp"
#include "hydro/SmoothingLengthSolver.hpp"
#include "integrate/TimeLine.hpp"
#include "io/InputError.hpp"
#include "io/Params.hpp"
#include "sph/Density.hpp"
#include "sph/Force.hpp"
#include "viscosity/SphVelocityGradient.hpp"

#include <sstream>
#include <stdexcept>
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
    //! Registry key.
    static constexpr const char* name =
        Conduction ? (Viscosity ? "sph+conduction+viscosity" : "sph+conduction")
                   : (Viscosity ? "sph+viscosity" : "sph");
    //! The force pass needs every j with i inside j's support as well as j inside i's.
    static constexpr NeighborCriterion criterion = NeighborCriterion::Symmetric;

    //! Reads the options from the resolved deck.
    explicit SphScheme(const io::RunConfig& c) : _max_iterations(c.hydro.h_max_iterations) {
        auto& p = _params;
        p.eos.gamma = c.scene.gamma;
        p.entropy = c.hydro.formulation == "entropy";
        p.neighbours = c.hydro.neighbours;
        p.h_tolerance = c.hydro.h_tolerance;
        p.cullen_dehnen = c.viscosity.mode == "cullen_dehnen";
        p.alpha = c.viscosity.alpha;
        p.alpha_min = c.viscosity.alpha_min;
        p.alpha_max = c.viscosity.alpha_max;
        p.beta = c.viscosity.beta;
        p.decay_length = c.viscosity.decay_length;
        p.balsara = c.viscosity.balsara;
        p.conduction_time_dependent = c.conductivity.mode == "time_dependent";
        p.alpha_c = c.conductivity.alpha;
        p.alpha_c_min = c.conductivity.alpha_min;
        p.alpha_c_max = c.conductivity.alpha_max;
        p.courant = c.time.courant;
        p.acceleration_eta = c.time.acceleration_eta;
        p.neighbour_step_ratio = c.time.neighbour_step_ratio;
        p.viscosity = physicalViscosityOf(c);
    }

    //! The options.
    const kernels::SphParams& params() const { return _params; }
    //! The evolved thermal variable: Entropy (A) or InternalEnergy (u).
    Field thermalField() const { return _params.entropy ? Field::Entropy : Field::InternalEnergy; }

    //! Fields this scheme allocates: conduction and the Cullen-Dehnen history only when on.
    FieldMask fields() const {
        FieldMask f = kCoreFields | Field::InternalEnergy | Field::Density | Field::Pressure |
                      Field::SoundSpeed | Field::Omega | Field::Acceleration | Field::ThermalRate |
                      Field::KickVelocity | Field::KickThermal | Field::SignalVelocity |
                      Field::TimeStepLimit | Field::StepBegin | Field::StepEnd |
                      Field::VelocityDivergence | Field::PreviousDivergence | Field::VelocityCurl |
                      Field::BalsaraSwitch | Field::ViscosityAlpha;
        if (_params.entropy)
            f = f | Field::Entropy;
        if (Conduction)
            f = f | Field::ConductivityAlpha;
        if (Viscosity)
            f = f | Field::ViscousVelocityGradient | Field::DiffusionTimeStep;
        return f;
    }
    //! Fields the passes read from neighbours, which alone need ghost rows.
    static constexpr FieldMask ghostFields() {
        return kDensityGhosts | kForceGhosts | kWakeUpGhosts;
    }

    //! Sets the switches' initial values, and the entropic function from u once rho is known.
    void initialise(HydroDriver<dim>& driver) {
        auto& p = driver.particles();
        Kokkos::deep_copy(p.single(Field::ViscosityAlpha), _params.alpha);
        if constexpr (Conduction)
            Kokkos::deep_copy(p.single(Field::ConductivityAlpha), _params.alpha_c);
        const IndexView<> all = allIndices("billow::Sph::all", p.nLocal());
        // The first density pass sees u: the deck and ICs give energies, not entropies.
        const bool entropy = _params.entropy;
        _params.entropy = false;
        density(driver, all, TimeLine{}, 0);
        _params.entropy = entropy;
        if (entropy) {
            const auto A = p.scalar(Field::Entropy);
            const auto u = p.scalar(Field::InternalEnergy);
            const auto rho = p.single(Field::Density);
            const auto eos = _params.eos;
            forEachIndex(
                "billow::Sph::entropyFromEnergy", all,
                KOKKOS_LAMBDA(const Index i) { A(i) = eos.entropyFromEnergy(rho(i), u(i)); });
        }
        thermodynamics(driver, all);
    }

    //! Density pass over `rows` with the h iteration (Newton-Raphson inside a bisection
    //! bracket); widens the neighbour search and repeats when a root lies beyond it.
    void density(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line,
                 int ti_now) {
        ScopedRegion region("billow::Sph::density");
        auto& p = driver.particles();
        // Views are re-read for every pass: a widening may reallocate the ghost storage.
        auto make_pass = [&](const HIterationState& state) {
            kernels::SphDensityPass<Kernel, Conduction, MemSpace> pass;
            pass.params = _params;
            pass.tick = line.tick();
            pass.ti_now = ti_now;
            pass.m = p.m;
            pass.v = p.v;
            if constexpr (Conduction)
                pass.u = p.scalar(Field::InternalEnergy);
            pass.div_previous = p.single(Field::PreviousDivergence);
            pass.thermal = p.scalar(thermalField());
            pass.h = p.h;
            pass.iteration = state.forPass<dim>(p.h);
            pass.step_begin = p.integer(Field::StepBegin);
            pass.c = p.single(Field::SoundSpeed);
            pass.rho = p.single(Field::Density);
            pass.omega = p.single(Field::Omega);
            pass.div = p.single(Field::VelocityDivergence);
            pass.curl = p.single(Field::VelocityCurl);
            pass.balsara = p.single(Field::BalsaraSwitch);
            pass.alpha = p.single(Field::ViscosityAlpha);
            if constexpr (Conduction)
                pass.alpha_c = p.single(Field::ConductivityAlpha);
            return pass;
        };
        solveSmoothingLengths(driver, rows, make_pass, kDensityGhosts, _max_iterations,
                              _params.neighbours, "billow::Sph::density");
    }

    //! P, c and u of `rows` from the thermal variable and rho.
    void thermodynamics(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        auto& p = driver.particles();
        const auto rho = p.single(Field::Density);
        const auto P = p.single(Field::Pressure);
        const auto c = p.single(Field::SoundSpeed);
        const auto u = p.scalar(Field::InternalEnergy);
        const auto q = p.scalar(thermalField());
        const auto eos = _params.eos;
        const bool entropy = _params.entropy;
        forEachIndex(
            "billow::Sph::thermodynamics", rows, KOKKOS_LAMBDA(const Index i) {
                const double u_i = entropy ? eos.energyFromEntropy(rho(i), q(i)) : q(i);
                u(i) = u_i;
                P(i) = eos.pressureFromEnergy(rho(i), u_i);
                c(i) = eos.soundSpeed(rho(i), P(i));
            });
        ExecSpace().fence();
    }

    //! Force pass over `rows`: accelerations, thermal rates, signal velocities and step limits
    //! (after the velocity gradients of `rows` when the physical viscosity is on).
    void force(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) const {
        auto& p = driver.particles();
        if constexpr (Viscosity) {
            kernels::SphVelocityGradientPass<Kernel, MemSpace> gradient;
            gradient.m = p.m;
            gradient.v = p.v;
            gradient.h = p.h;
            gradient.rho = p.single(Field::Density);
            gradient.grad_v = p.tensor(Field::ViscousVelocityGradient);
            driver.pass("billow::Sph::velocityGradient", FieldBit::Mass | FieldBit::Velocity,
                        gradient, rows);
        }
        kernels::SphForcePass<Kernel, Conduction, MemSpace, Viscosity> pass;
        pass.params = _params;
        pass.tick = line.tick();
        pass.m = p.m;
        pass.h = p.h;
        pass.rho = p.single(Field::Density);
        pass.P = p.single(Field::Pressure);
        pass.omega = p.single(Field::Omega);
        pass.c = p.single(Field::SoundSpeed);
        pass.alpha = p.single(Field::ViscosityAlpha);
        pass.balsara = p.single(Field::BalsaraSwitch);
        pass.v = p.v;
        if constexpr (Conduction) {
            pass.u = p.scalar(Field::InternalEnergy);
            pass.alpha_c = p.single(Field::ConductivityAlpha);
        }
        if constexpr (Viscosity) {
            pass.grad_v = p.tensor(Field::ViscousVelocityGradient);
            pass.dt_diffusion = p.scalar(Field::DiffusionTimeStep);
        }
        pass.step_begin = p.integer(Field::StepBegin);
        pass.step_end = p.integer(Field::StepEnd);
        pass.acceleration = p.vector(Field::Acceleration);
        pass.rate = p.scalar(Field::ThermalRate);
        pass.signal = p.single(Field::SignalVelocity);
        pass.dt_limit = p.scalar(Field::TimeStepLimit);
        driver.pass("billow::Sph::force", kForceGhosts, pass, rows);
    }

    //! Wakes inactive particles (`rows`) next to active ones with much faster signals or much
    //! shorter steps (eq. 2.21); returns how many were woken.
    int wakeUp(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) const {
        return wakeUpInactive(driver, rows, line, ti_now, factor, _params.neighbour_step_ratio,
                              _params.beta, Kernel::support, true, "billow::Sph::wakeUp");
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
    // Fields the density pass reads from neighbours (its velocity gradients for div v and the
    // switches, the conductivity's u).
    static constexpr FieldMask kDensityGhosts =
        FieldBit::Mass | FieldBit::Velocity | Field::PreviousDivergence | Field::SoundSpeed |
        (Conduction ? FieldMask(Field::InternalEnergy) : FieldMask());
    // Fields the force pass reads from neighbours; the physical viscosity's gradient pass reads
    // m and v only.
    static constexpr FieldMask kForceGhosts =
        FieldBit::Mass | FieldBit::SmoothingLength | FieldBit::Velocity | Field::Density |
        Field::Pressure | Field::Omega | Field::SoundSpeed | Field::ViscosityAlpha |
        Field::BalsaraSwitch | Field::StepBegin | Field::StepEnd |
        (Conduction ? Field::InternalEnergy | Field::ConductivityAlpha : FieldMask()) |
        (Viscosity ? FieldMask(Field::ViscousVelocityGradient) : FieldMask());

    kernels::SphParams _params;
    int _max_iterations;
};

} // namespace billow
