//! \brief Domains: rebalancing and migration.
#include "comm/Domains.hpp"

#include "comm/Migrate.hpp"
#include "core/Profiling.hpp"
#include "core/Reduce.hpp"

#include <vector>

namespace billow {

namespace Impl {

// Over all ranks: the lower (or upper) corner of the particles' bounding box. (Not in an
// unnamed namespace: nvcc's extended lambdas need a nameable enclosing function.)
template <int Dim>
kernels::Vec<Dim> extremum(const VectorView<Dim>& x, Index n, bool upper,
                           const Communicator& comm) {
    kernels::Vec<Dim> e;
    for (int d = 0; d < Dim; ++d) {
        double value = 0.0;
        if (upper)
            Kokkos::parallel_reduce(
                "billow::Domains::bounds", Kokkos::RangePolicy<ExecSpace>(0, n),
                KOKKOS_LAMBDA(const Index i, double& m) { m = x(i, d) > m ? x(i, d) : m; },
                Kokkos::Max<double>(value));
        else
            Kokkos::parallel_reduce(
                "billow::Domains::bounds", Kokkos::RangePolicy<ExecSpace>(0, n),
                KOKKOS_LAMBDA(const Index i, double& m) { m = x(i, d) < m ? x(i, d) : m; },
                Kokkos::Min<double>(value));
        e[d] = upper ? comm.max(value) : comm.min(value);
    }
    return e;
}

} // namespace Impl

template <int Dim>
std::array<kernels::Vec<Dim>, 2> boundingBox(const VectorView<Dim>& x, const Index n,
                                             const Communicator& comm) {
    const kernels::Vec<Dim> lo = Impl::extremum<Dim>(x, n, false, comm);
    return {lo, Impl::extremum<Dim>(x, n, true, comm)};
}

template <int Dim>
void Domains<Dim>::distribute(ParticleSet<Dim>& particles, const ScalarView<>& weight,
                              const Box<Dim>& box) {
    ScopedRegion region("billow::Domains::distribute");
    const Index n = particles.nLocal();
    const auto work = deterministicSum<1>(
        "billow::Domains::work", n, KOKKOS_LAMBDA(const Index i, double* s) { s[0] += weight(i); });
    const double heaviest = _comm.max(work[0]);
    const double mean = _comm.sumInRankOrder(std::vector<double>{work[0]})[0] / _comm.size();
    if (!_decomposed || heaviest > _imbalance * mean) {
        kernels::Vec<Dim> lo, hi;
        if (box.periodic) {
            for (int d = 0; d < Dim; ++d) {
                lo[d] = 0.0;
                hi[d] = box.length[d];
            }
        } else {
            const auto corners = boundingBox<Dim>(particles.x, n, _comm);
            lo = corners[0];
            hi = corners[1];
        }
        _decomposition =
            Decomposition<Dim>::bisect(particles.x, weight, n, lo, hi, box.periodic, _comm);
        _decomposed = true;
    }
    migrate(particles, _decomposition.owners(particles.x, n), _comm);
}

template std::array<kernels::Vec<1>, 2> boundingBox(const VectorView<1>&, Index,
                                                    const Communicator&);
template std::array<kernels::Vec<2>, 2> boundingBox(const VectorView<2>&, Index,
                                                    const Communicator&);
template std::array<kernels::Vec<3>, 2> boundingBox(const VectorView<3>&, Index,
                                                    const Communicator&);
template class Domains<1>;
template class Domains<2>;
template class Domains<3>;

} // namespace billow
