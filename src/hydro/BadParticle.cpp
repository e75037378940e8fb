//! \brief The bad-state check, compiled once per dimension.
#include "hydro/BadParticle.hpp"

#include <type_traits>

namespace billow {

template <int Dim>
std::pair<Index, const char*> firstBadParticle(const ParticleSet<Dim>& p, const IndexView<>& rows,
                                               Field thermal) {
    const auto rho = p.single(Field::Density);
    const auto q = p.scalar(thermal);
    const auto a = p.vector(Field::Acceleration);
    const auto q_dot = p.scalar(Field::ThermalRate);
    const auto x = p.x;
    const auto v = p.v;
    const auto h = p.h;
    Index first = -1;
    Kokkos::parallel_reduce(
        "billow::BadParticle::check",
        Kokkos::RangePolicy<ExecSpace>(0, static_cast<Index>(rows.extent(0))),
        KOKKOS_LAMBDA(const Index k, Index& m) {
            const Index i = rows(k);
            bool bad = !(rho(i) > 0.0 && rho(i) < 1e300) || !(h(i) > 0.0 && h(i) < 1e300) ||
                       !(q(i) >= 0.0 && q(i) < 1e300);
            // x * 0 == 0 fails exactly for NaN and infinities.
            bad = bad || !(q_dot(i) * 0.0 == 0.0);
            for (int d = 0; d < Dim; ++d)
                bad = bad || !(a(i, d) * 0.0 == 0.0) || !(v(i, d) * 0.0 == 0.0) ||
                      !(x(i, d) * 0.0 == 0.0);
            if (bad && i < m)
                m = i;
        },
        Kokkos::Min<Index>(first));
    if (first == Kokkos::reduction_identity<Index>::min())
        return {-1, nullptr};
    auto host = [&](const auto& view) {
        typename std::decay_t<decltype(view)>::non_const_value_type value = 0;
        Kokkos::deep_copy(value, Kokkos::subview(view, first));
        return static_cast<double>(value);
    };
    const double rho_i = host(rho), h_i = host(h), q_i = host(q), q_dot_i = host(q_dot);
    double v2 = 0.0;
    {
        const auto v_i = Kokkos::create_mirror_view_and_copy(
            Kokkos::HostSpace(), Kokkos::subview(v, first, Kokkos::ALL));
        for (int d = 0; d < Dim; ++d)
            v2 += v_i(d) * v_i(d);
    }
    if (!(rho_i > 0.0 && rho_i < 1e300))
        return {first, "Density"};
    if (!(h_i > 0.0 && h_i < 1e300))
        return {first, "SmoothingLength"};
    if (!(q_i >= 0.0 && q_i < 1e300))
        return {first, nameOf(thermal)};
    if (!(q_dot_i * 0.0 == 0.0))
        return {first, "ThermalRate"};
    if (!(v2 * 0.0 == 0.0))
        return {first, "Velocities"};
    return {first, "Acceleration or Coordinates"};
}

template std::pair<Index, const char*> firstBadParticle(const ParticleSet<1>&, const IndexView<>&,
                                                        Field);
template std::pair<Index, const char*> firstBadParticle(const ParticleSet<2>&, const IndexView<>&,
                                                        Field);
template std::pair<Index, const char*> firstBadParticle(const ParticleSet<3>&, const IndexView<>&,
                                                        Field);

} // namespace billow
