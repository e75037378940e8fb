//! \brief The h iteration's bookkeeping, compiled once per dimension.
#include "hydro/SmoothingLengthSolver.hpp"

#include "core/BadStateError.hpp"
#include "core/Select.hpp"

#include <sstream>

namespace billow {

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
IndexView<> gatherRows(const IndexView<>& rows, const IndexView<>& a, const IndexView<>& b) {
    const Index na = static_cast<Index>(a.extent(0)), nb = static_cast<Index>(b.extent(0));
    IndexView<> out("billow::SmoothingLength::rows", na + nb);
    Kokkos::parallel_for(
        "billow::SmoothingLength::gatherRows", Kokkos::RangePolicy<ExecSpace>(0, na + nb),
        KOKKOS_LAMBDA(const Index k) { out(k) = k < na ? rows(a(k)) : rows(b(k - na)); });
    return out;
}

//! Indices k of `rows` whose status is `s`.
IndexView<> rowsWithStatus(const IndexView<>& rows, const IntegerView<>& status,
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

template void setHLimits(const HydroDriver<1>&, const ScalarView<>&);
template void setHLimits(const HydroDriver<2>&, const ScalarView<>&);
template void setHLimits(const HydroDriver<3>&, const ScalarView<>&);
template void failToConverge(const HydroDriver<1>&, const IndexView<>&, int, double);
template void failToConverge(const HydroDriver<2>&, const IndexView<>&, int, double);
template void failToConverge(const HydroDriver<3>&, const IndexView<>&, int, double);

} // namespace Impl

} // namespace billow
