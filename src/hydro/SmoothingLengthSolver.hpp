//! \brief The smoothing-length iteration shared by the schemes: a density-like pass solves
//! N_ngb = V_d (2h)^d sum_j W(r_ij, h) per particle by Newton steps inside a bisection bracket
//! (kernels/sph/SmoothingLength.hpp), re-run over the particles not yet converged, with the
//! neighbour search widened and rebuilt whenever a root lies beyond it.
#pragma once

#include "hydro/HydroDriver.hpp"
#include "sph/SmoothingLength.hpp"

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

//! Sets h_limit to the largest h each local's current list can evaluate: half its search radius
//! less the distance particles moved since the list was built.
template <int Dim>
void setHLimits(const HydroDriver<Dim>& driver, const ScalarView<>& h_limit);
//! rows(a(k)) followed by rows(b(k)), ascending within each part.
IndexView<> gatherRows(const IndexView<>& rows, const IndexView<>& a, const IndexView<>& b);
//! Indices k of `rows` whose status is `s`.
IndexView<> rowsWithStatus(const IndexView<>& rows, const IntegerView<>& status,
                           kernels::HStatus s);
//! Throws BadStateError for the particles `rows` whose h did not converge.
template <int Dim>
[[noreturn]] void failToConverge(const HydroDriver<Dim>& driver, const IndexView<>& rows,
                                 int iterations, double neighbours);

} // namespace Impl

//! Runs the pass `make_pass(state)` over `rows` until every h has converged. A widening rebuilds
//! the list without reordering, so `rows` stay valid; `make_pass` is called again after it because
//! Views may be reallocated. Every decision to iterate is taken on global counts: each rank runs
//! the same passes.
template <int Dim, class MakePass>
void solveSmoothingLengths(HydroDriver<Dim>& driver, const IndexView<>& rows,
                           const MakePass& make_pass, int max_iterations, double neighbours,
                           const std::string& label) {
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
        driver.pass(label, pass, pending);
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
            driver.again(label, pass, pending);
        }
        if (driver.globalCount(pending.extent(0)) == 0)
            break;
        if (widenings > 30)
            Impl::failToConverge(driver, pending, iterations, neighbours);
        driver.rebuildNeighbors(false);
        driver.updateGhosts(neighbourFields(pass));
    }
}

} // namespace billow
