//! \brief KickDriftKick: the block-step leapfrog, compiled once per dimension.
#include "integrate/KickDriftKick.hpp"

#include "core/BadStateError.hpp"
#include "core/Select.hpp"

#include <sstream>

namespace billow {

template <int Dim>
void KickDriftKick<Dim>::beginSegment(double t, double t_next) {
    _line.begin = t;
    _line.length = t_next - t;
    _ti_now = 0;
    _max_ticks = maxTicks();
    auto& p = _driver.particles();
    const bool first = !_started;
    if (first) {
        _driver.rebuildNeighbors();
        _scheme.initialise(_driver);
        _started = true;
    }
    // Every particle starts a step here (all ended theirs at the previous segment's end).
    Kokkos::deep_copy(p.integer(Field::StepBegin), 0);
    Kokkos::deep_copy(p.integer(Field::StepEnd), 0);
    const auto all = everyone();
    if (_reactions) {
        // The opening reactions need the fluxes of the state they are applied to: evaluate
        // again after the previous segment's closing kicks.
        _scheme.force(_driver, all, _line);
        check(all);
        chooseSteps(all);
        _scheme.reactions(_driver, _line, _ti_now, false, true);
        openKicks(all);
        _scheme.applyOpeningReactions(_driver, _ti_now);
        return;
    }
    if (first) {
        _scheme.force(_driver, all, _line);
        check(all);
    }
    chooseSteps(all);
    openKicks(all);
}

template <int Dim>
bool KickDriftKick<Dim>::step() {
    ScopedRegion region("billow::KickDriftKick::step");
    auto& p = _driver.particles();
    const auto step_end = p.integer(Field::StepEnd);
    int ti_next = TimeLine::kTicks;
    Kokkos::parallel_reduce(
        "billow::KickDriftKick::nextTime", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()),
        KOKKOS_LAMBDA(const Index i, int& m) { m = step_end(i) < m ? step_end(i) : m; },
        Kokkos::Min<int>(ti_next));
    ti_next = static_cast<int>(_driver.globalMin(ti_next)); // ints below 2^31 are exact
    drift((ti_next - _ti_now) * _line.tick());
    _ti_now = ti_next;
    ++_steps;

    // A rebuild reorders the locals into new Views: fetch them again afterwards.
    _driver.refreshNeighbors();
    const auto end_now = p.integer(Field::StepEnd);
    const int ti_now = _ti_now;
    const auto active = selectIndices(
        "billow::KickDriftKick::active", p.nLocal(),
        KOKKOS_LAMBDA(const Index i) { return end_now(i) == ti_now; });
    _report.active = static_cast<long long>(active.extent(0));
    _report.active_global = _driver.globalCount(active.extent(0));
    _scheme.density(_driver, active, _line, _ti_now);
    _scheme.thermodynamics(_driver, active);
    _scheme.force(_driver, active, _line);
    const bool end = _ti_now == TimeLine::kTicks;
    if (!end)
        chooseSteps(active);
    if (_reactions) {
        // The partners' side of this evaluation's pairs, for the owners' closing half and
        // (unless the segment ends) their new opening half, computed on the fluxes' state.
        // The closing impulses go into the kicked v and e now, so the closing kicks carry
        // them; the opening ones follow the opening kicks.
        _scheme.reactions(_driver, _line, _ti_now, true, !end);
    }
    closeKicks(active);
    _scheme.thermodynamics(_driver, _reactions ? everyone() : active);
    check(active);
    if (end)
        return true;
    openKicks(active);
    if (_reactions)
        _scheme.applyOpeningReactions(_driver, _ti_now);
    _report.woken = 0;
    if (_time.wake_up && _time.step_mode == StepMode::Block) {
        // Fetched here: the density pass may have regrown the ghost storage.
        const auto begin_now = p.integer(Field::StepBegin);
        const auto inactive = selectIndices(
            "billow::KickDriftKick::inactive", p.nLocal(),
            KOKKOS_LAMBDA(const Index i) { return begin_now(i) != ti_now; });
        if (_driver.globalCount(inactive.extent(0)) > 0)
            _report.woken = _driver.globalCount(
                _scheme.wakeUp(_driver, inactive, _line, _ti_now, _time.wake_up_factor));
    }
    return false;
}

template <int Dim>
void KickDriftKick<Dim>::restore(const TimeLoopState& s) {
    _line.begin = s.segment_begin;
    _line.length = s.segment_length;
    _ti_now = s.ti_now;
    _max_ticks = s.max_ticks;
    _steps = s.steps;
    _started = true;
}

template <int Dim>
IndexView<> KickDriftKick<Dim>::everyone() const {
    return allIndices("billow::KickDriftKick::all", _driver.particles().nLocal());
}

template <int Dim>
int KickDriftKick<Dim>::maxTicks() const {
    int L = TimeLine::kTicks;
    if (_time.max_dt > 0.0)
        while (L > 1 && L * _line.tick() > _time.max_dt)
            L >>= 1;
    return L;
}

template <int Dim>
void KickDriftKick<Dim>::drift(double dt) {
    ScopedRegion region("billow::KickDriftKick::drift");
    auto& p = _driver.particles();
    const auto x = p.x;
    const auto v = p.v;
    const auto v_kick = p.vector(Field::KickVelocity);
    const auto a = p.vector(Field::Acceleration);
    const auto q = p.scalar(_scheme.thermalField());
    const auto q_dot = p.scalar(Field::ThermalRate);
    Kokkos::parallel_for(
        "billow::KickDriftKick::drift", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()),
        KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d) {
                x(i, d) += v_kick(i, d) * dt;
                v(i, d) += a(i, d) * dt;
            }
            q(i) += q_dot(i) * dt;
        });
    _scheme.predict(_driver, everyone(), dt);
}

template <int Dim>
void KickDriftKick<Dim>::closeKicks(const IndexView<>& rows) {
    auto& p = _driver.particles();
    const auto v = p.v;
    const auto v_kick = p.vector(Field::KickVelocity);
    const auto a = p.vector(Field::Acceleration);
    const auto q = p.scalar(_scheme.thermalField());
    const auto q_kick = p.scalar(Field::KickThermal);
    const auto q_dot = p.scalar(Field::ThermalRate);
    const auto step_begin = p.integer(Field::StepBegin);
    const double tick = _line.tick();
    const int ti_now = _ti_now;
    forEachIndex(
        "billow::KickDriftKick::closingKick", rows, KOKKOS_LAMBDA(const Index i) {
            const double half = 0.5 * (ti_now - step_begin(i)) * tick;
            for (int d = 0; d < Dim; ++d)
                v(i, d) = v_kick(i, d) + a(i, d) * half;
            q(i) = q_kick(i) + q_dot(i) * half;
        });
}

template <int Dim>
void KickDriftKick<Dim>::chooseSteps(const IndexView<>& rows) {
    auto& p = _driver.particles();
    const auto dt_limit = p.scalar(Field::TimeStepLimit);
    const auto step_end = p.integer(Field::StepEnd);
    const double tick = _line.tick();
    const int ti_now = _ti_now, max_ticks = _max_ticks;
    const Index n = static_cast<Index>(rows.extent(0));
    int shortest = max_ticks;
    Kokkos::parallel_reduce(
        "billow::KickDriftKick::assignSteps", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index k, int& m) {
            const Index i = rows(k);
            const int L = stepTicks(dt_limit(i), tick, ti_now, max_ticks);
            step_end(i) = ti_now + L;
            m = L < m ? L : m;
        },
        Kokkos::Min<int>(shortest));
    shortest = static_cast<int>(_driver.globalMin(shortest));
    if (shortest == 0)
        collapse(rows);
    if (_time.step_mode == StepMode::Global)
        forEachIndex(
            "billow::KickDriftKick::globalStep", rows,
            KOKKOS_LAMBDA(const Index i) { step_end(i) = ti_now + shortest; });
    ExecSpace().fence();
}

template <int Dim>
void KickDriftKick<Dim>::openKicks(const IndexView<>& rows) {
    auto& p = _driver.particles();
    const auto step_begin = p.integer(Field::StepBegin);
    const auto step_end = p.integer(Field::StepEnd);
    const double tick = _line.tick();
    const int ti_now = _ti_now;
    const auto v = p.v;
    const auto v_kick = p.vector(Field::KickVelocity);
    const auto a = p.vector(Field::Acceleration);
    const auto q = p.scalar(_scheme.thermalField());
    const auto q_kick = p.scalar(Field::KickThermal);
    const auto q_dot = p.scalar(Field::ThermalRate);
    const auto div = p.single(Field::VelocityDivergence);
    const auto div_previous = p.single(Field::PreviousDivergence);
    forEachIndex(
        "billow::KickDriftKick::openingKick", rows, KOKKOS_LAMBDA(const Index i) {
            step_begin(i) = ti_now;
            const double half = 0.5 * (step_end(i) - ti_now) * tick;
            for (int d = 0; d < Dim; ++d)
                v_kick(i, d) = v(i, d) + a(i, d) * half;
            q_kick(i) = q(i) + q_dot(i) * half;
            div_previous(i) = div(i);
        });
    ExecSpace().fence();
}

template <int Dim>
void KickDriftKick<Dim>::check(const IndexView<>& rows) const {
    const auto [i, field] = _scheme.firstBadState(_driver, rows);
    if (_driver.globalCount(i < 0 ? 0 : 1) == 0)
        return;
    std::ostringstream msg;
    if (i >= 0) {
        ParticleId id = 0;
        Kokkos::deep_copy(id, Kokkos::subview(_driver.particles().id, i));
        msg << "billow: particle id " << id << " has a bad " << field << " (NaN, infinite "
            << "or out of range) at step " << _steps << ", t = " << time();
    } else {
        msg << "billow: a particle on another rank has a bad state at step " << _steps
            << ", t = " << time();
    }
    throw BadStateError(msg.str());
}

template <int Dim>
void KickDriftKick<Dim>::collapse(const IndexView<>& rows) const {
    const auto dt_limit = _driver.particles().scalar(Field::TimeStepLimit);
    double dt_min = 0.0;
    Kokkos::parallel_reduce(
        "billow::KickDriftKick::dtMin",
        Kokkos::RangePolicy<ExecSpace>(0, static_cast<Index>(rows.extent(0))),
        KOKKOS_LAMBDA(const Index k, double& m) {
            m = dt_limit(rows(k)) < m ? dt_limit(rows(k)) : m;
        },
        Kokkos::Min<double>(dt_min));
    dt_min = _driver.globalMin(dt_min);
    std::ostringstream msg;
    msg << "billow: the time step collapsed to " << dt_min << " at t = " << time() << ", step "
        << _steps << ": below 2^-30 of the output interval " << _line.length;
    throw BadStateError(msg.str());
}

template class KickDriftKick<1>;
template class KickDriftKick<2>;
template class KickDriftKick<3>;

} // namespace billow
