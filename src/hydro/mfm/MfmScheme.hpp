//! \brief MfmScheme<Kernel, Riemann>: meshless finite mass (Hopkins 2015; thesis section 1.3
//! and 2.4) as passes on the generic driver: the volume pass inside the h iteration, then the
//! gradient, limiter and flux passes. Particles carry fixed masses, momentum and the specific
//! total energy e = u + v^2 / 2, so the pairwise fluxes conserve both. docs/schemes/mfm.md
//! maps each equation to its code.
#pragma once

#include "hydro/BadParticle.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/SharedSteps.hpp"
#include "hydro/SmoothingLengthSolver.hpp"
#include "integrate/TimeLine.hpp"
#include "io/Params.hpp"
#include "mfm/Flux.hpp"
#include "mfm/Gradients.hpp"
#include "mfm/SlopeLimiters.hpp"
#include "riemann/Solvers.hpp"

#include <string>
#include <type_traits>
#include <utility>

namespace billow {

//! The MFM scheme with smoothing kernel `Kernel` and face Riemann solver `Riemann`
//! (kernels::riemann::HllcSolver or ExactSolver).
template <class Kernel, class Riemann>
class MfmScheme {
public:
    using KernelType = Kernel;              //!< smoothing kernel
    static constexpr int dim = Kernel::dim; //!< spatial dimension
    //! Registry key: the default solver is plain "mfm".
    static constexpr const char* name =
        std::is_same_v<Riemann, kernels::riemann::HllcSolver> ? "mfm" : "mfm+exact";
    //! A face exists wherever either particle's kernel reaches the other.
    static constexpr NeighborCriterion criterion = NeighborCriterion::Symmetric;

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
    }

    //! The options.
    const kernels::MfmParams& params() const { return _params; }
    //! The evolved thermal variable: the specific total energy.
    Field thermalField() const { return Field::TotalEnergy; }

    //! Fields this scheme allocates.
    FieldMask fields() const {
        return kCoreFields | Field::InternalEnergy | Field::TotalEnergy | Field::Density |
               Field::Pressure | Field::SoundSpeed | Field::Acceleration | Field::ThermalRate |
               Field::KickVelocity | Field::KickThermal | Field::SignalVelocity |
               Field::TimeStepLimit | Field::StepBegin | Field::StepEnd |
               Field::VelocityDivergence | Field::PreviousDivergence | Field::GradientMatrix |
               Field::ConditionNumber | Field::DensityGradient | Field::PressureGradient |
               Field::VelocityGradient;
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
            pass.rho = p.scalar(Field::Density);
            pass.condition = p.scalar(Field::ConditionNumber);
            pass.B = p.tensor(Field::GradientMatrix);
            return pass;
        };
        solveSmoothingLengths(driver, rows, make_pass, FieldMask(), _max_iterations,
                              _params.neighbours, "billow::Mfm::volume");
    }

    //! u = e - v^2 / 2 (floored at energy_floor e), P and c of `rows`.
    void thermodynamics(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        auto& p = driver.particles();
        const auto rho = p.scalar(Field::Density);
        const auto P = p.scalar(Field::Pressure);
        const auto c = p.scalar(Field::SoundSpeed);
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
    void force(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) const {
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
        pass.rho = p.scalar(Field::Density);
        pass.P = p.scalar(Field::Pressure);
        pass.v = p.v;
        pass.B = p.tensor(Field::GradientMatrix);
        pass.grad_rho = p.vector(Field::DensityGradient);
        pass.grad_P = p.vector(Field::PressureGradient);
        pass.grad_v = p.tensor(Field::VelocityGradient);
        pass.div = p.scalar(Field::VelocityDivergence);
        driver.pass("billow::Mfm::gradients", FieldBit::Velocity | Field::Density | Field::Pressure,
                    pass, rows);
    }

    //! The slope limiter of `mfm.limiter` on the gradients of `rows` (eq. 2.22-2.26).
    void limitGradients(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        auto& p = driver.particles();
        kernels::MfmLimiterPass<Kernel, MemSpace> pass;
        pass.params = _params;
        pass.h = p.h;
        pass.rho = p.scalar(Field::Density);
        pass.P = p.scalar(Field::Pressure);
        pass.v = p.v;
        pass.condition = p.scalar(Field::ConditionNumber);
        pass.grad_rho = p.vector(Field::DensityGradient);
        pass.grad_P = p.vector(Field::PressureGradient);
        pass.grad_v = p.tensor(Field::VelocityGradient);
        driver.pass("billow::Mfm::limiter",
                    FieldBit::SmoothingLength | FieldBit::Velocity | Field::Density |
                        Field::Pressure,
                    pass, rows);
    }

    //! Riemann fluxes through every face of `rows` (eq. 1.86), and their step limits.
    void fluxes(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) const {
        auto& p = driver.particles();
        kernels::MfmFluxPass<Kernel, Riemann, MemSpace> pass;
        pass.params = _params;
        pass.tick = line.tick();
        pass.m = p.m;
        pass.h = p.h;
        pass.rho = p.scalar(Field::Density);
        pass.P = p.scalar(Field::Pressure);
        pass.c = p.scalar(Field::SoundSpeed);
        pass.v = p.v;
        pass.grad_rho = p.vector(Field::DensityGradient);
        pass.grad_P = p.vector(Field::PressureGradient);
        pass.B = p.tensor(Field::GradientMatrix);
        pass.grad_v = p.tensor(Field::VelocityGradient);
        pass.id = p.id;
        pass.step_begin = p.integer(Field::StepBegin);
        pass.step_end = p.integer(Field::StepEnd);
        pass.acceleration = p.vector(Field::Acceleration);
        pass.rate = p.scalar(Field::ThermalRate);
        pass.signal = p.scalar(Field::SignalVelocity);
        pass.dt_limit = p.scalar(Field::TimeStepLimit);
        const FieldMask ghosts = FieldBit::Mass | FieldBit::Id | FieldBit::SmoothingLength |
                                 FieldBit::Velocity | Field::Density | Field::Pressure |
                                 Field::SoundSpeed | Field::DensityGradient |
                                 Field::PressureGradient | Field::GradientMatrix |
                                 Field::VelocityGradient | Field::StepBegin | Field::StepEnd;
        driver.pass("billow::Mfm::flux", ghosts, pass, rows);
    }

    //! Wakes inactive particles (`rows`) next to active ones with much faster signals or much
    //! shorter steps (eq. 2.21, with the MFM signal velocity, beta = 1); returns how many.
    int wakeUp(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) const {
        return wakeUpInactive(driver, rows, line, ti_now, factor, _params.neighbour_step_ratio, 1.0,
                              "billow::Mfm::wakeUp");
    }

    //! Predicts rho and h of every local over dt from div v, as SPH does, then u, P and c from
    //! the drifted e and v.
    void predict(HydroDriver<dim>& driver, const IndexView<>& all, double dt) const {
        predictDensityAndH(driver, all, dt);
        thermodynamics(driver, all);
    }

    //! Index of the first particle in `rows` in a bad state and the field's name; -1 if none.
    std::pair<Index, const char*> firstBadState(const HydroDriver<dim>& driver,
                                                const IndexView<>& rows) const {
        return firstBadParticle(driver.particles(), rows, thermalField());
    }

private:
    kernels::MfmParams _params;
    int _max_iterations;
};

} // namespace billow
