//! \brief The smoothing-length iteration shared by the schemes: a density-like pass solves
//! N_ngb = V_d (2h)^d sum_j W(r_ij, h) per particle by Newton steps inside a bisection bracket
//! (kernels/sph/SmoothingLength.hpp), re-run over the particles not yet converged, with the
//! neighbour search widened and rebuilt whenever a root lies beyond it.
#pragma once

#include "core/BadStateError.hpp"
#include "core/Select.hpp"
#include "hydro/HydroDriver.hpp"
#include "sph/SmoothingLength.hpp"

#include <sstream>
#include <string>

namespace billow {

//! Per-local scratch of the h iteration, which the pass reads and writes.
struct HIterationState {
    ScalarView<> h_lo, h_hi; //!< bracket (h_hi < 0: no upper bound yet)
    ScalarView<> h_limit;    //!< largest h the current list can evaluate
    IntegerView<> status;    //!< kernels::HStatus per local

    //! The pass' view of the iteration, with the particles' current h.
    template <int Dim>
    kernels::HIteration<Dim, MemSpace> forPass(const ScalarView<>& h) const {
        return {h, h_lo, h_hi, h_limit, status};
    }
};

namespace Impl {

//! The largest h each local's current list can evaluate: half its search radius less the
//! distance particles moved since the list was built.
template <int Dim>
void setHLimits(const HydroDriver<Dim>& driver, const ScalarView<>& h_limit) {
    const auto h_built = driver.listSmoothingLengths();
    const double factor = driver.searchFactor();
    const double margin = 2.0 * driver.displacement();
    Kokkos::parallel_for(
        "billow::SmoothingLength::limit", Kokkos::RangePolicy<ExecSpace>(0, h_limit.extent(0)),
        KOKKOS_LAMBDA(const Index i) { h_limit(i) = 0.5 * (factor * h_built(i) - margin); });
}

//! rows(a(k)) followed by rows(b(k)), ascending within each part.
inline IndexView<> gatherRows(const IndexView<>& rows, const IndexView<>& a, const IndexView<>& b) {
    const Index na = static_cast<Index>(a.extent(0)), nb = static_cast<Index>(b.extent(0));
    IndexView<> out("billow::SmoothingLength::rows", na + nb);
    Kokkos::parallel_for(
        "billow::SmoothingLength::gatherRows", Kokkos::RangePolicy<ExecSpace>(0, na + nb),
        KOKKOS_LAMBDA(const Index k) { out(k) = k < na ? rows(a(k)) : rows(b(k - na)); });
    return out;
}

//! Indices k of `rows` whose status is `s`.
inline IndexView<> rowsWithStatus(const IndexView<>& rows, const IntegerView<>& status,
                                  kernels::HStatus s) {
    const int wanted = static_cast<int>(s);
    return selectIndices(
        "billow::SmoothingLength::select", static_cast<Index>(rows.extent(0)),
        KOKKOS_LAMBDA(const Index k) { return status(rows(k)) == wanted; });
}

//! Throws for particles whose h did not converge.
template <int Dim>
[[noreturn]] void failToConverge(const HydroDriver<Dim>& driver, const IndexView<>& rows,
                                 int iterations, double neighbours) {
    std::ostringstream msg;
    msg << "billow: the smoothing-length iteration did not converge for "
        << driver.globalCount(rows.extent(0)) << " particles after " << iterations
        << " iterations (";
    if (rows.extent(0) > 0) {
        Index i = 0;
        Kokkos::deep_copy(i, Kokkos::subview(rows, 0));
        ParticleId id = 0;
        double h = 0.0;
        Kokkos::deep_copy(id, Kokkos::subview(driver.particles().id, i));
        Kokkos::deep_copy(h, Kokkos::subview(driver.particles().h, i));
        msg << "first on this rank: particle id " << id << ", h = " << h;
    } else {
        msg << "none on this rank";
    }
    msg << ", target hydro.neighbours = " << neighbours
        << "); raise hydro.h_max_iterations or hydro.h_tolerance";
    throw BadStateError(msg.str());
}

} // namespace Impl

//! Runs the pass `make_pass(state)` over `rows` until every h has converged. `ghosts` are the
//! fields the pass reads from ghosts. A widening rebuilds the list without reordering, so
//! `rows` stay valid; `make_pass` is called again after it because Views may be reallocated.
//! Every decision to iterate is taken on global counts: each rank runs the same passes.
template <int Dim, class MakePass>
void solveSmoothingLengths(HydroDriver<Dim>& driver, const IndexView<>& rows,
                           const MakePass& make_pass, FieldMask ghosts, int max_iterations,
                           double neighbours, const std::string& label) {
    const Index n = driver.particles().nLocal();
    HIterationState state;
    state.h_lo = ScalarView<>("billow::SmoothingLength::hLo", n);
    state.h_hi = ScalarView<>("billow::SmoothingLength::hHi", n);
    state.h_limit = ScalarView<>("billow::SmoothingLength::hLimit", n);
    state.status = IntegerView<>("billow::SmoothingLength::status", n);
    Kokkos::deep_copy(state.h_hi, -1.0);

    IndexView<> pending = rows;
    int iterations = 0;
    for (int widenings = 0; driver.globalCount(pending.extent(0)) > 0; ++widenings) {
        Impl::setHLimits(driver, state.h_limit);
        const auto pass = make_pass(state);
        driver.pass(label, ghosts, pass, pending);
        for (;;) {
            ++iterations;
            const auto wider =
                Impl::rowsWithStatus(pending, state.status, kernels::HStatus::NeedsWiderSearch);
            const auto iterating =
                Impl::rowsWithStatus(pending, state.status, kernels::HStatus::Iterating);
            if (iterations > max_iterations)
                Impl::failToConverge(driver, pending, iterations, neighbours);
            if (driver.globalCount(wider.extent(0)) > 0) {
                // Widen: a rebuild for the current h grows the radius by the skin.
                pending = Impl::gatherRows(pending, wider, iterating);
                break;
            }
            if (driver.globalCount(iterating.extent(0)) == 0) {
                pending = IndexView<>();
                break;
            }
            pending = Impl::gatherRows(pending, iterating, IndexView<>());
            driver.pass(label, FieldMask(), pass, pending);
        }
        if (driver.globalCount(pending.extent(0)) == 0)
            break;
        if (widenings > 30)
            Impl::failToConverge(driver, pending, iterations, neighbours);
        driver.rebuildNeighbors(false);
        driver.updateGhosts(ghosts);
    }
}

} // namespace billow
