//! \brief SphScheme<Kernel, Conduction>: OpenGadget3-flavoured SPH (thesis chapter 1.2 and
//! 2.3) as a sequence of passes on the generic driver: the density pass with the h iteration,
//! the force pass, and the wake-up pass. docs/schemes/sph.md maps each equation to its code.
#pragma once

#include "core/BadStateError.hpp"
#include "core/Select.hpp"
#include "hydro/HydroDriver.hpp"
#include "integrate/TimeLine.hpp"
#include "io/InputError.hpp"
#include "io/Params.hpp"
#include "sph/Density.hpp"
#include "sph/Force.hpp"
#include "sph/WakeUp.hpp"

#include <sstream>
#include <stdexcept>

namespace billow {

//! The SPH scheme with smoothing kernel `Kernel`; `Conduction` compiles the artificial
//! conductivity into the passes (and allocates its fields) when true.
template <class Kernel, bool Conduction>
class SphScheme {
public:
    using KernelType = Kernel;              //!< smoothing kernel
    static constexpr int dim = Kernel::dim; //!< spatial dimension
    static constexpr const char* name = Conduction ? "sph+conduction" : "sph"; //!< registry key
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
        return f;
    }

    //! Sets the switches' initial values, and the entropic function from u once rho is known.
    void initialise(HydroDriver<dim>& driver) {
        auto& p = driver.particles();
        Kokkos::deep_copy(p.scalar(Field::ViscosityAlpha), _params.alpha);
        if constexpr (Conduction)
            Kokkos::deep_copy(p.scalar(Field::ConductivityAlpha), _params.alpha_c);
        const IndexView<> all = allIndices("billow::Sph::all", p.nLocal());
        // The first density pass sees u: the deck and ICs give energies, not entropies.
        const bool entropy = _params.entropy;
        _params.entropy = false;
        density(driver, all, TimeLine{}, 0);
        _params.entropy = entropy;
        if (entropy) {
            const auto A = p.scalar(Field::Entropy);
            const auto u = p.scalar(Field::InternalEnergy);
            const auto rho = p.scalar(Field::Density);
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
        const Index n = p.nLocal();
        ScalarView<> h_lo("billow::Sph::hLo", n), h_hi("billow::Sph::hHi", n);
        ScalarView<> h_limit("billow::Sph::hLimit", n);
        IntegerView<> status("billow::Sph::hStatus", n);
        Kokkos::deep_copy(h_hi, -1.0);
        // Views are re-read after every widening: a rebuild may reallocate the ghost storage.
        auto makePass = [&]() {
            kernels::SphDensityPass<Kernel, Conduction, MemSpace> pass;
            pass.params = _params;
            pass.tick = line.tick();
            pass.ti_now = ti_now;
            pass.m = p.m;
            pass.v = p.v;
            if constexpr (Conduction)
                pass.u = p.scalar(Field::InternalEnergy);
            pass.div_previous = p.scalar(Field::PreviousDivergence);
            pass.thermal = p.scalar(thermalField());
            pass.h = p.h;
            pass.h_lo = h_lo;
            pass.h_hi = h_hi;
            pass.h_limit = h_limit;
            pass.status = status;
            pass.step_begin = p.integer(Field::StepBegin);
            pass.c = p.scalar(Field::SoundSpeed);
            pass.rho = p.scalar(Field::Density);
            pass.omega = p.scalar(Field::Omega);
            pass.div = p.scalar(Field::VelocityDivergence);
            pass.curl = p.scalar(Field::VelocityCurl);
            pass.balsara = p.scalar(Field::BalsaraSwitch);
            pass.alpha = p.scalar(Field::ViscosityAlpha);
            if constexpr (Conduction)
                pass.alpha_c = p.scalar(Field::ConductivityAlpha);
            return pass;
        };
        FieldMask ghosts =
            FieldBit::Mass | FieldBit::Velocity | Field::PreviousDivergence | Field::SoundSpeed;
        if constexpr (Conduction)
            ghosts = ghosts | Field::InternalEnergy;

        IndexView<> pending = rows;
        int iterations = 0;
        for (int widenings = 0; pending.extent(0) > 0; ++widenings) {
            setLimits(driver, h_limit);
            const auto pass = makePass();
            driver.pass("billow::Sph::density", ghosts, pass, pending);
            for (;;) {
                ++iterations;
                const auto wider = selectIndices(
                    "billow::Sph::hWiden", static_cast<Index>(pending.extent(0)),
                    KOKKOS_LAMBDA(const Index k) {
                        return status(pending(k)) ==
                               static_cast<int>(kernels::HStatus::NeedsWiderSearch);
                    });
                const auto iterating = selectIndices(
                    "billow::Sph::hPending", static_cast<Index>(pending.extent(0)),
                    KOKKOS_LAMBDA(const Index k) {
                        return status(pending(k)) == static_cast<int>(kernels::HStatus::Iterating);
                    });
                if (iterations > _max_iterations)
                    failToConverge(driver, pending, iterations);
                if (wider.extent(0) > 0) {
                    // Widen: a rebuild for the current h (the list limit) grows the radius by
                    // the skin; locals keep their order so `rows` and the brackets stay valid.
                    pending = gather(pending, wider, iterating);
                    break;
                }
                if (iterating.extent(0) == 0) {
                    pending = IndexView<>();
                    break;
                }
                pending = gather(pending, iterating, IndexView<>());
                driver.pass("billow::Sph::density", FieldMask(), pass, pending);
            }
            if (pending.extent(0) == 0)
                break;
            if (widenings > 30)
                failToConverge(driver, pending, iterations);
            driver.rebuildNeighbors(false);
            driver.updateGhosts(ghosts);
        }
    }

    //! P, c and u of `rows` from the thermal variable and rho.
    void thermodynamics(HydroDriver<dim>& driver, const IndexView<>& rows) const {
        auto& p = driver.particles();
        const auto rho = p.scalar(Field::Density);
        const auto P = p.scalar(Field::Pressure);
        const auto c = p.scalar(Field::SoundSpeed);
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

    //! Force pass over `rows`: accelerations, thermal rates, signal velocities and step limits.
    void force(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line) const {
        auto& p = driver.particles();
        kernels::SphForcePass<Kernel, Conduction, MemSpace> pass;
        pass.params = _params;
        pass.tick = line.tick();
        pass.m = p.m;
        pass.h = p.h;
        pass.rho = p.scalar(Field::Density);
        pass.P = p.scalar(Field::Pressure);
        pass.omega = p.scalar(Field::Omega);
        pass.c = p.scalar(Field::SoundSpeed);
        pass.alpha = p.scalar(Field::ViscosityAlpha);
        pass.balsara = p.scalar(Field::BalsaraSwitch);
        pass.v = p.v;
        if constexpr (Conduction) {
            pass.u = p.scalar(Field::InternalEnergy);
            pass.alpha_c = p.scalar(Field::ConductivityAlpha);
        }
        pass.step_begin = p.integer(Field::StepBegin);
        pass.step_end = p.integer(Field::StepEnd);
        pass.acceleration = p.vector(Field::Acceleration);
        pass.rate = p.scalar(Field::ThermalRate);
        pass.signal = p.scalar(Field::SignalVelocity);
        pass.dt_limit = p.scalar(Field::TimeStepLimit);
        FieldMask ghosts = FieldBit::Mass | FieldBit::SmoothingLength | FieldBit::Velocity |
                           Field::Density | Field::Pressure | Field::Omega | Field::SoundSpeed |
                           Field::ViscosityAlpha | Field::BalsaraSwitch | Field::StepBegin |
                           Field::StepEnd;
        if constexpr (Conduction)
            ghosts = ghosts | Field::InternalEnergy | Field::ConductivityAlpha;
        driver.pass("billow::Sph::force", ghosts, pass, rows);
    }

    //! Wakes inactive particles (`rows`) next to active ones with much faster signals or much
    //! shorter steps (eq. 2.21); returns how many were woken.
    int wakeUp(HydroDriver<dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) const {
        auto& p = driver.particles();
        Kokkos::View<int, MemSpace> woken("billow::Sph::woken");
        kernels::WakeUpPass<dim, MemSpace> pass;
        pass.factor = factor;
        pass.step_ratio = _params.neighbour_step_ratio;
        pass.beta = _params.beta;
        pass.tick = line.tick();
        pass.ti_now = ti_now;
        pass.v = p.v;
        pass.c = p.scalar(Field::SoundSpeed);
        pass.signal = p.scalar(Field::SignalVelocity);
        pass.step_begin = p.integer(Field::StepBegin);
        pass.step_end = p.integer(Field::StepEnd);
        pass.acceleration = p.vector(Field::Acceleration);
        pass.kick_velocity = p.vector(Field::KickVelocity);
        pass.rate = p.scalar(Field::ThermalRate);
        pass.kick_thermal = p.scalar(Field::KickThermal);
        pass.woken = woken;
        driver.pass("billow::Sph::wakeUp",
                    FieldBit::Velocity | Field::SoundSpeed | Field::StepBegin | Field::StepEnd,
                    pass, rows);
        int count = 0;
        Kokkos::deep_copy(count, woken);
        return count;
    }

    //! Predicts rho and h of every local over dt from div v (rho ~ exp(-div v dt), h ~ rho^(-1/d)
    //! as Gadget does), then P, c and u from the drifted thermal variable.
    void predict(HydroDriver<dim>& driver, const IndexView<>& all, double dt) const {
        auto& p = driver.particles();
        const auto rho = p.scalar(Field::Density);
        const auto div = p.scalar(Field::VelocityDivergence);
        const auto h = p.h;
        forEachIndex(
            "billow::Sph::predict", all, KOKKOS_LAMBDA(const Index i) {
                const double x = div(i) * dt;
                rho(i) *= math::exp(-x);
                h(i) *= math::exp(x / dim);
            });
        thermodynamics(driver, all);
    }

    //! Index of the first particle in `rows` with a non-finite or non-positive density, h or
    //! thermal variable, or a non-finite acceleration, and the field's name; -1 if none.
    std::pair<Index, const char*> firstBadState(const HydroDriver<dim>& driver,
                                                const IndexView<>& rows) const {
        const auto& p = driver.particles();
        const auto rho = p.scalar(Field::Density);
        const auto q = p.scalar(thermalField());
        const auto a = p.vector(Field::Acceleration);
        const auto q_dot = p.scalar(Field::ThermalRate);
        const auto x = p.x;
        const auto v = p.v;
        const auto h = p.h;
        Index first = -1;
        Kokkos::parallel_reduce(
            "billow::Sph::checkState",
            Kokkos::RangePolicy<ExecSpace>(0, static_cast<Index>(rows.extent(0))),
            KOKKOS_LAMBDA(const Index k, Index& m) {
                const Index i = rows(k);
                bool bad = !(rho(i) > 0.0 && rho(i) < 1e300) || !(h(i) > 0.0 && h(i) < 1e300) ||
                           !(q(i) >= 0.0 && q(i) < 1e300);
                // x * 0 == 0 fails exactly for NaN and infinities.
                bad = bad || !(q_dot(i) * 0.0 == 0.0);
                for (int d = 0; d < dim; ++d)
                    bad = bad || !(a(i, d) * 0.0 == 0.0) || !(v(i, d) * 0.0 == 0.0) ||
                          !(x(i, d) * 0.0 == 0.0);
                if (bad && i < m)
                    m = i;
            },
            Kokkos::Min<Index>(first));
        if (first == Kokkos::reduction_identity<Index>::min())
            return {-1, nullptr};
        auto host = [&](const ScalarView<>& view) {
            double value = 0.0;
            Kokkos::deep_copy(value, Kokkos::subview(view, first));
            return value;
        };
        const double rho_i = host(rho), h_i = host(h), q_i = host(q), q_dot_i = host(q_dot);
        double v2 = 0.0;
        {
            const auto v_i = Kokkos::create_mirror_view_and_copy(
                Kokkos::HostSpace(), Kokkos::subview(v, first, Kokkos::ALL));
            for (int d = 0; d < dim; ++d)
                v2 += v_i(d) * v_i(d);
        }
        if (!(rho_i > 0.0 && rho_i < 1e300))
            return {first, "Density"};
        if (!(h_i > 0.0 && h_i < 1e300))
            return {first, "SmoothingLength"};
        if (!(q_i >= 0.0 && q_i < 1e300))
            return {first, nameOf(thermalField())};
        if (!(q_dot_i * 0.0 == 0.0))
            return {first, "ThermalRate"};
        if (!(v2 * 0.0 == 0.0))
            return {first, "Velocities"};
        return {first, "Acceleration or Coordinates"};
    }

    // The helpers below are public only because CUDA's extended lambdas may not live in
    // private member functions.

    //! The largest h each local's current list can evaluate: half its search radius less
    //! the distance particles moved since the list was built.
    static void setLimits(HydroDriver<dim>& driver, const ScalarView<>& h_limit) {
        const auto radius = driver.searchRadius();
        const double margin = 2.0 * driver.displacement();
        Kokkos::parallel_for(
            "billow::Sph::hLimit", Kokkos::RangePolicy<ExecSpace>(0, h_limit.extent(0)),
            KOKKOS_LAMBDA(const Index i) { h_limit(i) = 0.5 * (radius(i) - margin); });
    }

    //! rows(a(k)) followed by rows(b(k)), ascending within each part.
    static IndexView<> gather(const IndexView<>& rows, const IndexView<>& a, const IndexView<>& b) {
        const Index na = static_cast<Index>(a.extent(0)), nb = static_cast<Index>(b.extent(0));
        IndexView<> out("billow::Sph::rows", na + nb);
        Kokkos::parallel_for(
            "billow::Sph::gatherRows", Kokkos::RangePolicy<ExecSpace>(0, na + nb),
            KOKKOS_LAMBDA(const Index k) { out(k) = k < na ? rows(a(k)) : rows(b(k - na)); });
        return out;
    }

    //! Throws for particles whose h did not converge.
    [[noreturn]] void failToConverge(const HydroDriver<dim>& driver, const IndexView<>& rows,
                                     int iterations) const {
        Index i = 0;
        Kokkos::deep_copy(i, Kokkos::subview(rows, 0));
        ParticleId id = 0;
        double h = 0.0;
        Kokkos::deep_copy(id, Kokkos::subview(driver.particles().id, i));
        Kokkos::deep_copy(h, Kokkos::subview(driver.particles().h, i));
        std::ostringstream msg;
        msg << "billow: the smoothing-length iteration did not converge for " << rows.extent(0)
            << " particles after " << iterations << " iterations (first: particle id " << id
            << ", h = " << h << ", target hydro.neighbours = " << _params.neighbours
            << "); raise hydro.h_max_iterations or hydro.h_tolerance";
        throw BadStateError(msg.str());
    }

private:
    kernels::SphParams _params;
    int _max_iterations;
};

} // namespace billow
