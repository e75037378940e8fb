//! \brief The pair loops' lane form (src/neighbors/NeighborLoop.hpp): the same sums, to the bit,
//! as one pair at a time in list order, whatever the lane count and the list's form; and the
//! SPH and MFM passes' lanes that must not count (beyond the supports, or at r = 0) add nothing,
//! which is what lets their lane form compute every listed pair without a branch.
#include "mfm/Flux.hpp"
#include "mfm/Gradients.hpp"
#include "mfm/SlopeLimiters.hpp"
#include "neighbors/NeighborLoop.hpp"
#include "smoothing/KernelList.hpp"
#include "sph/Density.hpp"
#include "sph/Force.hpp"
#include "support/RandomParticles.hpp"
#include "viscosity/SphVelocityGradient.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace billow;

//! A pass in the lane form whose sums depend on the order of the pairs: a plain sum of
//! rounded terms, and a chain that halves what it had before each term.
struct OrderProbe {
    static constexpr int Dim = 3;
    ScalarView<> value;             //!< per particle
    ScalarView<> sum, chain;        //!< outputs
    Kokkos::View<int*, MemSpace> n; //!< output: pairs visited

    struct Accumulator {
        double sum, chain;
        int n;
    };
    template <int L>
    struct Lanes {
        double term[L], link[L];
    };

    KOKKOS_INLINE_FUNCTION void begin(const int i, Accumulator& a) const {
        a.sum = 0.0;
        a.chain = value(i);
        a.n = 0;
    }
    template <int L>
    KOKKOS_INLINE_FUNCTION void pairTerms(const Accumulator&, const int j,
                                          const kernels::PairGeometry<Dim>& pair, Lanes<L>& t,
                                          const int l) const {
        t.term[l] = value(j) / (1.0 + pair.r2);
        t.link[l] = pair.r * value(j);
    }
    template <int L>
    KOKKOS_INLINE_FUNCTION static void addTerms(const Lanes<L>& t, const int l, Accumulator& a) {
        a.sum += t.term[l];
        a.chain = 0.5 * a.chain + t.link[l];
        ++a.n;
    }
    KOKKOS_INLINE_FUNCTION void finish(const int i, const Accumulator& a) const {
        sum(i) = a.sum;
        chain(i) = a.chain;
        n(i) = a.n;
    }
};

struct ProbeResult {
    std::vector<double> sum, chain;
    std::vector<int> n;
};

//! Runs the probe over `list` with `Lanes` neighbours at a time.
template <int Lanes>
ProbeResult runProbe(const NeighborList<3>& list, const VectorView<3>& x,
                     const ScalarView<>& value) {
    OrderProbe probe{value, ScalarView<>("sum", list.n_query), ScalarView<>("chain", list.n_query),
                     Kokkos::View<int*, MemSpace>("n", list.n_query)};
    billow::Impl::neighborTraversal<Lanes, 3>("test::probe", list, x, probe,
                                              billow::Impl::AllRows{}, list.n_query);
    const auto sum = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe.sum);
    const auto chain = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe.chain);
    const auto n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe.n);
    return {{sum.data(), sum.data() + list.n_query},
            {chain.data(), chain.data() + list.n_query},
            {n.data(), n.data() + list.n_query}};
}

//! The probe's sums one pair at a time on the host, over the decoded rows in list order.
ProbeResult probeReference(const NeighborList<3>& list, const VectorView<3>& x_view,
                           const ScalarView<>& value_view) {
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x_view);
    const auto value = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), value_view);
    const ListedRows rows = listedRows(list);
    ProbeResult ref;
    for (Index i = 0; i < list.n_query; ++i) {
        double sum = 0.0, chain = value(i);
        int n = 0;
        for (std::size_t k = rows.offsets[i]; k < rows.offsets[i + 1]; ++k) {
            const Index j = rows.neighbors[k];
            double r2 = 0.0;
            for (int d = 0; d < 3; ++d)
                r2 += (x(i, d) - x(j, d)) * (x(i, d) - x(j, d));
            sum += value(j) / (1.0 + r2);
            chain = 0.5 * chain + std::sqrt(r2) * value(j);
            ++n;
        }
        ref.sum.push_back(sum);
        ref.chain.push_back(chain);
        ref.n.push_back(n);
    }
    return ref;
}

void expectSameBits(const ProbeResult& got, const ProbeResult& ref, const char* what) {
    ASSERT_EQ(got.n, ref.n) << what;
    for (std::size_t i = 0; i < ref.sum.size(); ++i) {
        ASSERT_EQ(got.sum[i], ref.sum[i]) << what << ", row " << i;
        ASSERT_EQ(got.chain[i], ref.chain[i]) << what << ", row " << i;
    }
}

// Outside the TEST body: nvcc allows no device lambda in a class' private member function.
void fillRadiusAndValue(const ParticleSet<3>& p, const ScalarView<>& radius,
                        const ScalarView<>& value) {
    const auto h = p.h;
    const auto x = p.x;
    Kokkos::parallel_for(
        "test::fill", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()), KOKKOS_LAMBDA(const Index i) {
            radius(i) = 2.0 * h(i);
            value(i) = 1.0 + x(i, 0) / 3.0 - x(i, 1) * x(i, 2) / 7.0;
        });
}

//! The cell grid of the cube [0, L]^3, cells at least `width` wide.
CellGrid<3> cubeGrid(const double L, const double width) {
    kernels::Vec<3> lo, hi;
    for (int d = 0; d < 3; ++d) {
        lo[d] = 0.0;
        hi[d] = L;
    }
    return CellGrid<3>::make(lo, hi, width, 1 << 20);
}

TEST(PairLanes, LanesSumInListOrderWhateverTheirNumberAndTheListForm) {
    if (!std::is_same_v<MemSpace, Kokkos::HostSpace>)
        GTEST_SKIP() << "the reference repeats the host's arithmetic (a device may fuse it)";
    // Rows of ~60 to over 512 neighbours (more than one decoded batch of a bit row), so that
    // rows end inside a block of lanes, on a block's end, and across batches.
    const Index n = 2500;
    const double L = 5.0;
    auto p = test::makeParticles<3>(n, L, 0.3, 1.1, test::Layout::Random, 17);
    ScalarView<> radius("radius", n), value("value", n);
    fillRadiusAndValue(p, radius, value);
    const auto grid = cubeGrid(L, 2.2);
    std::size_t longest = 0;
    for (const auto storage :
         {NeighborStorage::Indices, NeighborStorage::Bits, NeighborStorage::Cells}) {
        const auto list = buildNeighborList<3, ExecSpace>(
            p.x, radius, n, n, grid, NeighborCriterion::Symmetric, {}, storage);
        const ProbeResult ref = probeReference(list, p.x, value);
        for (const int count : ref.n)
            longest = std::max(longest, static_cast<std::size_t>(count));
        expectSameBits(runProbe<1>(list, p.x, value), ref, "1 lane");
        expectSameBits(runProbe<5>(list, p.x, value), ref, "5 lanes");
        expectSameBits(runProbe<32>(list, p.x, value), ref, "32 lanes");
        expectSameBits(runProbe<BILLOW_PAIR_LANES>(list, p.x, value), ref, "the build's lanes");
    }
    EXPECT_GT(longest, 512u);
}

// The SPH passes on three host particles: i = 0, and j = 1 or 2 placed as each case needs.
using Kernel = kernels::SmoothingKernel<kernels::WendlandC6Def, 3>;
// The other two kernels the SPH lane tests run with: the quintic spline's dW/dr(0) is not 0.
using Quintic = kernels::SmoothingKernel<kernels::QuinticSplineDef, 3>;
using Cubic = kernels::SmoothingKernel<kernels::CubicSplineDef, 3>;
using HostScalars = Kokkos::View<double*, Kokkos::HostSpace>;
using HostVectors = Kokkos::View<double* [3], Kokkos::HostSpace>;
using HostInts = Kokkos::View<int*, Kokkos::HostSpace>;
// The fields the particle store holds in float (FieldKind::Single and its vector and tensor).
using HostSingleVectors = Kokkos::View<float* [3], Kokkos::HostSpace>;
using HostSingleTensors = Kokkos::View<float* [3][3], Kokkos::HostSpace>;

//! Three particles' values of one field, held as `T`.
template <class T = double>
Kokkos::View<T*, Kokkos::HostSpace> filled(const std::string& name, const double a, const double b,
                                           const double c) {
    Kokkos::View<T*, Kokkos::HostSpace> s(name, 3);
    s(0) = a;
    s(1) = b;
    s(2) = c;
    return s;
}

HostVectors velocities() {
    HostVectors v("v", 3);
    for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d)
            v(k, d) = 0.3 * (k + 1) - 0.2 * d * k;
    return v;
}

kernels::PairGeometry<3> geometry(const double r) {
    kernels::PairGeometry<3> pair;
    pair.dx[0] = 0.6 * r;
    pair.dx[1] = -0.8 * r;
    pair.dx[2] = 0.0;
    pair.r2 = pair.dx[0] * pair.dx[0] + pair.dx[1] * pair.dx[1];
    pair.r = std::sqrt(pair.r2);
    return pair;
}

//! Whether x and y are the same bits (-0 and +0 differ).
bool same(const double x, const double y) {
    return std::memcmp(&x, &y, sizeof(double)) == 0;
}

template <class Pass>
typename Pass::Accumulator afterLane(const Pass& pass, const typename Pass::Accumulator& a,
                                     const int j, const double r) {
    typename Pass::template Lanes<1> t;
    pass.pairTerms(a, j, geometry(r), t, 0);
    auto out = a;
    Pass::addTerms(t, 0, out);
    return out;
}

template <class K>
kernels::SphDensityPass<K, true, Kokkos::HostSpace> densityPass() {
    kernels::SphDensityPass<K, true, Kokkos::HostSpace> pass;
    pass.m = filled("m", 1.0, 1.3, 0.7);
    pass.v = velocities();
    pass.u = filled("u", 2.0, 3.0, 1.5);
    pass.div_previous = filled<float>("div_previous", -0.1, 0.2, -0.3);
    pass.h = filled("h", 0.5, 0.5, 0.5);
    pass.c = filled<float>("c", 1.0, 1.2, 0.9);
    return pass;
}

template <class K>
void expectDensityLanesThatDoNotCountAddNothing() {
    SCOPED_TRACE(K::Definition::name);
    const auto pass = densityPass<K>();
    typename std::remove_const_t<decltype(pass)>::Accumulator a;
    pass.begin(0, a);
    // Beyond i's support (2 h_i = 1), and at it.
    for (const double r : {1.25, 1.0}) {
        const auto b = afterLane(pass, a, 2, r);
        EXPECT_TRUE(same(b.n, a.n) && same(b.dn_dh, a.dn_dh) && same(b.rho, a.rho) &&
                    same(b.drho_dh, a.drho_dh) && same(b.R, a.R) && same(b.div, a.div) &&
                    same(b.v_sig, a.v_sig))
            << "r = " << r;
        for (int d = 0; d < 3; ++d)
            EXPECT_TRUE(same(b.curl[d], a.curl[d]) && same(b.grad_u[d], a.grad_u[d])) << r;
    }
    // Just inside.
    const auto inside = afterLane(pass, a, 2, 0.9);
    EXPECT_GT(inside.n, a.n);
    EXPECT_NE(inside.div, a.div);
    // At r = 0 (a particle on top of i) only the kernel's own terms count: no gradient there.
    const auto on_top = afterLane(pass, a, 1, 0.0);
    const double W0 = K::valuesAt(0.0, a.inv_H).W;
    EXPECT_EQ(on_top.n, a.n + W0);
    EXPECT_EQ(on_top.rho, a.rho + 1.3 * W0);
    EXPECT_TRUE(same(on_top.div, a.div));
    for (int d = 0; d < 3; ++d)
        EXPECT_TRUE(same(on_top.curl[d], a.curl[d]) && same(on_top.grad_u[d], a.grad_u[d]));
    EXPECT_TRUE(same(on_top.v_sig, a.v_sig));
}

// The Wendland kernel's dW/dr is exactly 0 at r = 0, the quintic spline's is not (-1e-15): a
// lane at r = 0 must add nothing for a reason other than the kernel.
TEST(PairLanes, DensityLanesBeyondTheSupportOrAtZeroDistanceAddOnlyWhatTheyShould) {
    expectDensityLanesThatDoNotCountAddNothing<Kernel>();
    expectDensityLanesThatDoNotCountAddNothing<Quintic>();
    expectDensityLanesThatDoNotCountAddNothing<Cubic>();
}

template <class K>
void expectForceLanesThatDoNotCountAddNothing() {
    SCOPED_TRACE(K::Definition::name);
    kernels::SphForcePass<K, true, Kokkos::HostSpace> pass;
    pass.m = filled("m", 1.0, 1.3, 0.7);
    pass.h = filled("h", 0.5, 0.3, 0.7);
    pass.rho = filled<float>("rho", 1.0, 1.1, 0.9);
    pass.P = filled<float>("P", 2.5, 2.0, 3.0);
    pass.omega = filled<float>("omega", 1.0, 0.98, 1.02);
    pass.c = filled<float>("c", 1.0, 1.2, 0.9);
    pass.alpha = filled<float>("alpha", 0.5, 0.1, 1.0);
    pass.balsara = filled<float>("balsara", 0.9, 0.2, 1.0);
    pass.v = velocities();
    pass.u = filled("u", 2.0, 3.0, 1.5);
    pass.alpha_c = filled<float>("alpha_c", 0.1, 0.3, 0.0);
    pass.step_begin = HostInts("step_begin", 3);
    pass.step_end = HostInts("step_end", 3);
    for (int k = 0; k < 3; ++k)
        pass.step_end(k) = 8 >> k; // steps of 8, 4 and 2 ticks
    typename std::remove_const_t<decltype(pass)>::Accumulator a;
    pass.begin(0, a);
    const auto unchanged = [&](const decltype(a)& b) {
        bool all = same(b.du_pdv, a.du_pdv) && same(b.du_diss, a.du_diss) &&
                   same(b.v_sig, a.v_sig) && b.min_step == a.min_step;
        for (int d = 0; d < 3; ++d)
            all = all && same(b.a[d], a.a[d]);
        return all;
    };
    // 2 h_0 = 1, 2 h_2 = 1.4: outside both beyond 1.4, inside j's support only below it.
    EXPECT_TRUE(unchanged(afterLane(pass, a, 2, 1.5)));
    EXPECT_TRUE(unchanged(afterLane(pass, a, 2, 1.4)));
    const auto in_j_only = afterLane(pass, a, 2, 1.2);
    EXPECT_NE(in_j_only.a[0], a.a[0]);
    EXPECT_EQ(in_j_only.min_step, 2);
    // At r = 0 a pair has no direction: nothing counts, not even its signal velocity or step.
    EXPECT_TRUE(unchanged(afterLane(pass, a, 1, 0.0)));
}

TEST(PairLanes, ForceLanesOutsideBothSupportsOrAtZeroDistanceAddNothing) {
    expectForceLanesThatDoNotCountAddNothing<Kernel>();
    expectForceLanesThatDoNotCountAddNothing<Quintic>();
    expectForceLanesThatDoNotCountAddNothing<Cubic>();
}

TEST(PairLanes, LimiterLanesOutsideTheSupportOrAtZeroDistanceLeaveTheExtremes) {
    kernels::MfmLimiterPass<Kernel, Kokkos::HostSpace> pass;
    pass.h = filled("h", 0.5, 0.5, 0.5);
    pass.rho = filled<float>("rho", 1.0, 1.1, 0.5);
    pass.P = filled<float>("P", 2.5, 2.0, 9.0);
    pass.v = velocities();
    pass.grad_rho = HostSingleVectors("grad_rho", 3);
    pass.grad_P = HostSingleVectors("grad_P", 3);
    pass.grad_v = HostSingleTensors("grad_v", 3);
    for (int d = 0; d < 3; ++d)
        pass.grad_rho(0, d) = 0.1 * (d + 1);
    typename decltype(pass)::Accumulator a;
    pass.begin(0, a);
    const auto unchanged = [&](const decltype(a)& b) {
        bool all = true;
        for (int q = 0; q < 5; ++q)
            all = all && same(b.phi_min[q], a.phi_min[q]) && same(b.phi_max[q], a.phi_max[q]) &&
                  same(b.d_min[q], a.d_min[q]) && same(b.d_max[q], a.d_max[q]);
        return all;
    };
    EXPECT_TRUE(unchanged(afterLane(pass, a, 2, 1.25))); // beyond 2 h_i = 1
    EXPECT_TRUE(unchanged(afterLane(pass, a, 2, 1.0)));
    EXPECT_TRUE(unchanged(afterLane(pass, a, 2, 0.0))); // on top of i
    const auto inside = afterLane(pass, a, 2, 0.9);
    EXPECT_EQ(inside.phi_min[0], 0.5);
    EXPECT_EQ(inside.phi_max[1], 9.0);
    EXPECT_GT(inside.d_max[0], 0.0); // grad rho_i . (x_face - x_i) > 0 for this j
}

TEST(PairLanes, MfmVolumeAndGradientLanesBeyondTheSupportAddNothing) {
    const auto h = filled("h", 0.5, 0.5, 0.5); // 2 h_i = 1
    kernels::MfmVolumePass<Kernel, Kokkos::HostSpace> volume;
    volume.h = h;
    decltype(volume)::Accumulator a;
    volume.begin(0, a);
    for (const double r : {1.25, 1.0}) {
        const auto b = afterLane(volume, a, 2, r);
        bool unchanged = same(b.n, a.n) && same(b.dn_dh, a.dn_dh);
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col)
                unchanged = unchanged && same(b.E[row][col], a.E[row][col]);
        EXPECT_TRUE(unchanged) << "volume, r = " << r;
    }
    EXPECT_GT(afterLane(volume, a, 2, 0.9).n, a.n);

    kernels::MfmGradientPass<Kernel, Kokkos::HostSpace> gradient;
    gradient.h = h;
    gradient.rho = filled<float>("rho", 1.0, 1.1, 0.9);
    gradient.P = filled<float>("P", 2.5, 2.0, 3.0);
    gradient.v = velocities();
    decltype(gradient)::Accumulator g;
    gradient.begin(0, g);
    for (const double r : {1.25, 1.0}) {
        const auto b = afterLane(gradient, g, 2, r);
        bool unchanged = true;
        for (int e = 0; e < 3; ++e) {
            unchanged = unchanged && same(b.s_rho[e], g.s_rho[e]) && same(b.s_P[e], g.s_P[e]);
            for (int d = 0; d < 3; ++d)
                unchanged = unchanged && same(b.s_v[d][e], g.s_v[d][e]);
        }
        EXPECT_TRUE(unchanged) << "gradient, r = " << r;
    }
    EXPECT_NE(afterLane(gradient, g, 2, 0.9).s_rho[0], g.s_rho[0]);
}

template <class K>
void expectVelocityGradientLanesAreInteract() {
    SCOPED_TRACE(K::Definition::name);
    kernels::SphVelocityGradientPass<K, Kokkos::HostSpace> pass;
    pass.m = filled("m", 1.0, 1.3, 0.7);
    pass.v = velocities();
    pass.h = filled("h", 0.5, 0.5, 0.5); // 2 h_i = 1
    typename decltype(pass)::Accumulator a;
    pass.begin(0, a);
    // One lane from i's own (zero) sums, where a last-bit difference of a term shows, and the
    // same lane after a first pair: beyond i's support, at it, at r = 0 and inside, it adds
    // what interact adds, to the bit (nothing in the first three cases).
    auto after_first = a;
    pass.interact(0, 1, geometry(0.4), after_first);
    for (const auto& start : {a, after_first}) {
        for (const double r : {1.25, 1.0, 0.0, 0.9, 0.3}) {
            const auto lane = afterLane(pass, start, 2, r);
            auto one = start;
            pass.interact(0, 2, geometry(r), one);
            bool equal = true;
            for (int d = 0; d < 3; ++d)
                for (int e = 0; e < 3; ++e)
                    equal = equal && same(lane.G[d][e], one.G[d][e]);
            EXPECT_TRUE(equal) << "r = " << r;
        }
    }
    EXPECT_NE(afterLane(pass, a, 2, 0.9).G[0][0], a.G[0][0]);
}

TEST(PairLanes, VelocityGradientLanesAddWhatOnePairAtATimeAdds) {
    expectVelocityGradientLanesAreInteract<Kernel>();
    expectVelocityGradientLanesAreInteract<Quintic>();
    expectVelocityGradientLanesAreInteract<Cubic>();
}

//! G of every particle of `list` from SphVelocityGradientPass, `Lanes` neighbours at a time
//! (1: interact, one pair at a time).
template <int Lanes>
std::vector<double> velocityGradients(const NeighborList<3>& list, const ParticleSet<3>& p,
                                      const ScalarView<>& m) {
    kernels::SphVelocityGradientPass<Kernel, MemSpace> pass;
    pass.m = m;
    pass.v = p.v;
    pass.h = p.h;
    pass.rho = SingleView<>("rho", p.nLocal());
    Kokkos::deep_copy(pass.rho, 1.0f);
    pass.grad_v = TensorView<3>("grad_v", p.nLocal());
    billow::Impl::neighborTraversal<Lanes, 3>("test::velocityGradient", list, p.x, pass,
                                              billow::Impl::AllRows{}, list.n_query);
    const auto G = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), pass.grad_v);
    return {G.data(), G.data() + G.size()};
}

// Outside the TEST body: nvcc allows no device lambda in a class' private member function.
void fillVelocitiesAndMasses(const ParticleSet<3>& p, const ScalarView<>& m,
                             const ScalarView<>& radius) {
    const auto x = p.x;
    const auto v = p.v;
    const auto h = p.h;
    Kokkos::parallel_for(
        "test::fill", Kokkos::RangePolicy<ExecSpace>(0, p.nLocal()), KOKKOS_LAMBDA(const Index i) {
            m(i) = 1.0 + 0.1 * x(i, 2);
            v(i, 0) = 0.3 * x(i, 1) - 0.1 * x(i, 2) * x(i, 2);
            v(i, 1) = -0.2 * x(i, 0) + 0.05 * x(i, 0) * x(i, 1);
            v(i, 2) = 0.1 * x(i, 0) * x(i, 2);
            radius(i) = 1.1 * Kernel::support * h(i); // with a skin: the list holds padding
        });
}

TEST(PairLanes, VelocityGradientTraversalInLanesIsThePairAtATimeOne) {
    if (!std::is_same_v<MemSpace, Kokkos::HostSpace>)
        GTEST_SKIP() << "lanes are a host form (a device thread takes one pair at a time)";
    const Index n = 1500;
    const double L = 4.0;
    auto p = test::makeParticles<3>(n, L, 0.3, 0.5, test::Layout::Random, 23);
    ScalarView<> m("m", n), radius("radius", n);
    fillVelocitiesAndMasses(p, m, radius);
    const auto grid = cubeGrid(L, 1.1);
    const auto list = buildNeighborList<3, ExecSpace>(
        p.x, radius, n, n, grid, NeighborCriterion::Gather, {}, NeighborStorage::Indices);
    const auto one = velocityGradients<1>(list, p, m);
    const auto lanes = velocityGradients<BILLOW_PAIR_LANES>(list, p, m);
    const auto lanes5 = velocityGradients<5>(list, p, m);
    ASSERT_EQ(one.size(), lanes.size());
    std::size_t nonzero = 0;
    for (std::size_t k = 0; k < one.size(); ++k) {
        ASSERT_TRUE(same(lanes[k], one[k])) << "entry " << k;
        ASSERT_TRUE(same(lanes5[k], one[k])) << "entry " << k;
        nonzero += one[k] != 0.0 ? 1 : 0;
    }
    EXPECT_GT(nonzero, one.size() / 2);
}

//! The MFM flux pass on three host particles with distinct states, gradients and matrices.
template <bool Pairwise>
kernels::MfmFluxPass<Cubic, kernels::riemann::HllcSolver, Kokkos::HostSpace, false, Pairwise>
fluxPass() {
    kernels::MfmFluxPass<Cubic, kernels::riemann::HllcSolver, Kokkos::HostSpace, false, Pairwise>
        pass;
    auto& f = pass.face;
    f.params.mfm.limiter =
        Pairwise ? kernels::SlopeLimiter::Gizmo : kernels::SlopeLimiter::Springel;
    f.m = filled("m", 1.0, 1.3, 0.7);
    f.h = filled("h", 0.5, 0.4, 0.7);
    f.rho = filled<float>("rho", 1.0, 1.1, 0.9);
    f.P = filled<float>("P", 2.5, 2.0, 3.0);
    f.v = velocities();
    f.grad_rho = HostSingleVectors("grad_rho", 3);
    f.grad_P = HostSingleVectors("grad_P", 3);
    f.B = HostSingleTensors("B", 3);
    f.grad_v = HostSingleTensors("grad_v", 3);
    for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) {
            f.grad_rho(k, d) = 0.2 * (d + 1) - 0.1 * k;
            f.grad_P(k, d) = -0.3 * d + 0.2 * k;
            for (int e = 0; e < 3; ++e) {
                f.grad_v(k, d, e) = 0.05 * (d - e) + 0.02 * k;
                f.B(k, d, e) = (d == e ? 2.0 + k : 0.1 * (d + e));
            }
        }
    f.id = Kokkos::View<std::int64_t*, Kokkos::HostSpace>("id", 3);
    for (int k = 0; k < 3; ++k)
        f.id(k) = 10 - 3 * k; // i = 0 has the highest ID: it is b of its pairs
    pass.c = filled<float>("c", 1.0, 1.2, 0.9);
    pass.step_begin = HostInts("step_begin", 3);
    pass.step_end = HostInts("step_end", 3);
    for (int k = 0; k < 3; ++k)
        pass.step_end(k) = 8 >> k; // steps of 8, 4 and 2 ticks
    return pass;
}

template <bool Pairwise>
void expectFluxLanesWithoutAFaceAddNoFlux() {
    SCOPED_TRACE(Pairwise ? "with the pairwise limiter" : "without the pairwise limiter");
    const auto pass = fluxPass<Pairwise>();
    typename std::remove_const_t<decltype(pass)>::Accumulator a;
    pass.begin(0, a);
    const auto sameFlux = [&](const decltype(a)& b) {
        bool all = same(b.dE, a.dE);
        for (int d = 0; d < 3; ++d)
            all = all && same(b.dp[d], a.dp[d]);
        return all;
    };
    // 2 h_0 = 1, 2 h_2 = 1.4: no face beyond 1.4, but as one pair at a time did, a listed
    // neighbour's signal velocity and step count.
    for (const double r : {1.5, 1.4}) {
        const auto b = afterLane(pass, a, 2, r);
        EXPECT_TRUE(sameFlux(b)) << "r = " << r;
        EXPECT_EQ(b.min_step, 2) << "r = " << r;
    }
    // Nor does a padding neighbour's non-finite field (here a NaN in its B) reach the sums.
    auto broken = fluxPass<Pairwise>();
    broken.face.B(2, 0, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(sameFlux(afterLane(broken, a, 2, 1.5)));
    const auto in_j_only = afterLane(pass, a, 2, 1.2);
    EXPECT_NE(in_j_only.dp[0], a.dp[0]);
    EXPECT_NE(in_j_only.dE, a.dE);
    // At r = 0 nothing counts, not even the signal velocity or the step.
    const auto on_top = afterLane(pass, a, 1, 0.0);
    EXPECT_TRUE(sameFlux(on_top));
    EXPECT_TRUE(same(on_top.v_sig, a.v_sig));
    EXPECT_EQ(on_top.min_step, a.min_step);
}

TEST(PairLanes, MfmFluxLanesWithoutAFaceAddNoFlux) {
    expectFluxLanesWithoutAFaceAddNoFlux<false>();
    expectFluxLanesWithoutAFaceAddNoFlux<true>();
}

//! The flux lane of the pair (i, j) on i, at distance r along geometry()'s direction.
template <class Pass>
typename Pass::Accumulator fluxOn(const Pass& pass, const int i, const int j, const double r) {
    typename Pass::Accumulator a;
    pass.begin(i, a);
    auto pair = geometry(r);
    if (i > j) // the geometry is x_i - x_j: the other one sees it reversed
        for (int d = 0; d < 3; ++d)
            pair.dx[d] = -pair.dx[d];
    typename Pass::template Lanes<1> t;
    pass.pairTerms(a, j, pair, t, 0);
    Pass::addTerms(t, 0, a);
    return a;
}

// The face picks its sides by selection, not by a call per order: i's and j's lanes of a pair
// must still be exact negatives, whichever of them has the lower ID.
template <bool Pairwise>
void expectFluxLanesOfBothSidesCancel() {
    SCOPED_TRACE(Pairwise ? "with the pairwise limiter" : "without the pairwise limiter");
    const auto pass = fluxPass<Pairwise>();
    for (const int j : {1, 2})
        for (const double r : {0.3, 0.8}) {
            const auto on_i = fluxOn(pass, 0, j, r);
            const auto on_j = fluxOn(pass, j, 0, r);
            EXPECT_NE(on_i.dE, 0.0);
            EXPECT_EQ(on_i.dE, -on_j.dE) << "j = " << j << ", r = " << r;
            for (int d = 0; d < 3; ++d)
                EXPECT_EQ(on_i.dp[d], -on_j.dp[d]) << "j = " << j << ", r = " << r;
        }
}

TEST(PairLanes, MfmFluxLanesOfBothSidesOfAPairCancel) {
    expectFluxLanesOfBothSidesCancel<false>();
    expectFluxLanesOfBothSidesCancel<true>();
}

// Where a side's reconstruction leaves rho <= 0, that side's rho and P fall back to first order
// (by a select): the face is then the one whose side has no rho and P gradients.
TEST(PairLanes, MfmFluxLaneFallsBackToFirstOrderWhereASideWouldBeNegative) {
    auto steep = fluxPass<false>();
    auto first_order = fluxPass<false>(); // fields of its own
    // Particle 2's density falls by 100 per unit length towards 0: negative at the face.
    for (int d = 0; d < 3; ++d) {
        steep.face.grad_rho(2, d) = -100.0 * geometry(1.0).dx[d];
        first_order.face.grad_rho(2, d) = 0.0;
        first_order.face.grad_P(2, d) = 0.0;
    }
    const auto with_steep = fluxOn(steep, 0, 2, 0.5);
    const auto with_first_order = fluxOn(first_order, 0, 2, 0.5);
    EXPECT_TRUE(same(with_steep.dE, with_first_order.dE));
    for (int d = 0; d < 3; ++d)
        EXPECT_TRUE(same(with_steep.dp[d], with_first_order.dp[d]));
    EXPECT_TRUE(std::isfinite(with_steep.dE));
}

// The lane forms clamp u = r / H to 1 instead of branching: every shape and its derivative
// must vanish there.
template <class K>
void expectZeroAtTheSupport() {
    const double inv_H = 1.0 / 1.7;
    const auto edge = K::valuesInside(1.0, inv_H);
    EXPECT_EQ(edge.W, 0.0) << K::Definition::name << " " << K::dim << "D";
    EXPECT_EQ(edge.dWdr, 0.0) << K::Definition::name << " " << K::dim << "D";
    EXPECT_EQ(edge.dWdh, 0.0) << K::Definition::name << " " << K::dim << "D";
    EXPECT_EQ(K::dWdrInside(1.0, inv_H), 0.0) << K::Definition::name << " " << K::dim << "D";
}

template <class... Defs>
void forEveryKernel(kernels::KernelDefList<Defs...>) {
    (expectZeroAtTheSupport<kernels::SmoothingKernel<Defs, 1>>(), ...);
    (expectZeroAtTheSupport<kernels::SmoothingKernel<Defs, 2>>(), ...);
    (expectZeroAtTheSupport<kernels::SmoothingKernel<Defs, 3>>(), ...);
}

TEST(PairLanes, EveryKernelVanishesAtTheSupportWhereTheLanesClampU) {
    forEveryKernel(kernels::AllKernelDefs{});
}

} // namespace
