//! \brief Totals of the conserved quantities and the density check.
#include "analysis/Totals.hpp"

#include "core/Reduce.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace billow::analysis {

template <int Dim>
Totals totals(const ParticleSet<Dim>& particles, const Communicator& comm) {
    const auto m = particles.m;
    const auto v = particles.v;
    const bool has_u = particles.has(Field::InternalEnergy);
    const auto u = has_u ? particles.scalar(Field::InternalEnergy) : ScalarView<>();
    const auto sums = deterministicSum<3 + Dim>(
        "billow::Totals::totals", particles.nLocal(), KOKKOS_LAMBDA(const Index i, double* s) {
            double v2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                v2 += v(i, d) * v(i, d);
                s[3 + d] += m(i) * v(i, d);
            }
            s[0] += m(i);
            s[1] += 0.5 * m(i) * v2;
            s[2] += has_u ? m(i) * u(i) : 0.0;
        });
    const std::vector<double> global =
        comm.sumInRankOrder(std::vector<double>(sums.begin(), sums.end()));
    Totals t;
    t.mass = global[0];
    t.kinetic = global[1];
    t.internal = global[2];
    for (int d = 0; d < Dim; ++d)
        t.momentum[d] = global[3 + d];
    return t;
}

template <int Dim>
std::string densitySummary(const ParticleSet<Dim>& p, const Box<Dim>& box,
                           const Communicator& comm) {
    if (!p.has(Field::Density))
        return "";
    const auto rho = p.single(Field::Density);
    const auto m = p.m;
    const auto mass = deterministicSum<1>(
        "billow::Totals::densityCheck", p.nLocal(),
        KOKKOS_LAMBDA(const Index i, double* s) { s[0] += m(i); });
    const auto sums = comm.sumInRankOrder(std::vector<double>{mass[0]});
    double lo = 0.0, hi = 0.0;
    Kokkos::parallel_reduce(
        "billow::Totals::densityRange", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()),
        KOKKOS_LAMBDA(const Index i, double& a, double& b) {
            a = rho(i) < a ? rho(i) : a;
            b = rho(i) > b ? rho(i) : b;
        },
        Kokkos::Min<double>(lo), Kokkos::Max<double>(hi));
    lo = comm.min(lo);
    hi = comm.max(hi);
    const double mean = sums[0] / box.volume();
    std::ostringstream s;
    s << "density check: box mean M/V = " << mean << ", SPH density min " << lo << " max " << hi
      << " (max relative deviation " << std::max(hi - mean, mean - lo) / mean << ")";
    return s.str();
}

template Totals totals(const ParticleSet<1>&, const Communicator&);
template Totals totals(const ParticleSet<2>&, const Communicator&);
template Totals totals(const ParticleSet<3>&, const Communicator&);
template std::string densitySummary(const ParticleSet<1>&, const Box<1>&, const Communicator&);
template std::string densitySummary(const ParticleSet<2>&, const Box<2>&, const Communicator&);
template std::string densitySummary(const ParticleSet<3>&, const Box<3>&, const Communicator&);

} // namespace billow::analysis
