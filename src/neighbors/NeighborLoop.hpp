//! \brief The one generic neighbour traversal every pass runs through (gather form).
//!
//! Particle i accumulates over its list in registers and writes only itself: deterministic and
//! free of atomics. A pass supplies Accumulator, begin(i, acc), interact(i, j, pair, acc) and
//! finish(i, acc); it never writes a loop of its own. A pass in the lane form supplies Lanes<L>
//! (the terms of L pairs), pairTerms (one lane, without a branch) and addTerms (one lane into
//! the sums): the traversal computes the terms of L neighbours in a loop the compiler
//! vectorises, then adds them in list order, so the sums are the same bits as one pair at a
//! time, whatever L. A pass may have both forms (MFM's flux pass): the traversal then takes
//! interact where lanes would not vectorise, with one lane (a GPU thread, a build without
//! gathers) or where the pass says so (use_lanes = false), so that interact can skip the
//! list's padding.
#pragma once

#include "Math.hpp"
#include "Pair.hpp"
#include "neighbors/NeighborList.hpp"
#include "neighbors/PairLanes.hpp"

#include <string>
#include <type_traits>

namespace billow {

namespace Impl {
//! Row k of a traversal is particle k (all rows).
struct AllRows {
    //! The particle of row k.
    KOKKOS_INLINE_FUNCTION Index operator()(const Index k) const { return k; }
};
//! Row k of a traversal is particle rows(k) (a subset, e.g. the active particles).
template <class Space>
struct SelectedRows {
    Kokkos::View<const Index*, typename Space::memory_space> rows; //!< particle per row
    //! The particle of row k.
    KOKKOS_INLINE_FUNCTION Index operator()(const Index k) const { return rows(k); }
};

//! The geometry of the pair (i, j), i at xi: of j's nearest image along the dimensions where
//! `grid` (the list's) wraps.
template <int Dim, class XView>
KOKKOS_FORCEINLINE_FUNCTION kernels::PairGeometry<Dim>
pairGeometry(const double (&xi)[Dim], const XView& x, const Index j, const CellGrid<Dim>& grid) {
    kernels::PairGeometry<Dim> pair;
    pair.r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
        pair.dx[d] = grid.separation(xi[d] - x(j, d), d);
        pair.r2 += pair.dx[d] * pair.dx[d];
    }
    pair.r = math::sqrt(pair.r2);
    return pair;
}

//! Whether a pass' lanes vectorise: true unless the pass sets `static constexpr bool use_lanes
//! = false` (a pair body that would not vectorise, where computing the list's padding costs
//! more than the branch that skips it).
template <class Pass, class = void>
struct UsesLanes : std::true_type {};
template <class Pass>
struct UsesLanes<Pass, std::void_t<decltype(Pass::use_lanes)>>
    : std::bool_constant<Pass::use_lanes> {};

//! Whether a pass takes the lane form: Lanes<L>, pairTerms and addTerms instead of interact.
template <class Pass, class = void>
struct HasLanes : std::false_type {};
template <class Pass>
struct HasLanes<Pass, std::void_t<typename Pass::template Lanes<1>>> : UsesLanes<Pass> {};

//! Whether a pass has interact (one pair at a time).
template <class Pass, class = void>
struct HasInteract : std::false_type {};
template <class Pass>
struct HasInteract<Pass, std::void_t<decltype(&Pass::interact)>> : std::true_type {};

//! Adds the neighbours of row i (at xi) to `acc`, `HostLanes` at a time on the host where the
//! pass has the lane form. A function of its own: nvcc's extended lambdas may not capture a
//! variable first inside `if constexpr`. Always inlined: out of line (GCC's choice otherwise),
//! the accumulator lives in memory behind its reference instead of in registers.
template <int HostLanes, int Dim, class Pass, class Space, class XView>
KOKKOS_FORCEINLINE_FUNCTION void
accumulateRow(const NeighborList<Dim, Space>& list, const XView& x, const Pass& pass, const Index i,
              const double (&xi)[Dim], typename Pass::Accumulator& acc) {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
    constexpr int kLanes = 1;
#else
    constexpr int kLanes = HostLanes;
#endif
    const CellGrid<Dim> grid = list.grid; // a local copy: its periods stay in registers
    // One lane computes the padding for nothing: a pass that has interact too takes it there.
    if constexpr (HasLanes<Pass>::value && (kLanes > 1 || !HasInteract<Pass>::value)) {
        // The terms of kLanes neighbours first, in a loop without branches that the compiler
        // vectorises, then their sums in list order: the same sums, to the bit, as one pair at
        // a time.
        forEachListedRun(list, i, [&](const Index* row, const int n) {
            for (int first = 0; first < n; first += kLanes) {
                const int lanes = n - first < kLanes ? n - first : kLanes;
                typename Pass::template Lanes<kLanes> terms;
                for (int l = 0; l < lanes; ++l) {
                    const Index j = row[first + l];
                    pass.pairTerms(acc, j, pairGeometry<Dim>(xi, x, j, grid), terms, l);
                }
                for (int l = 0; l < lanes; ++l)
                    Pass::addTerms(terms, l, acc);
            }
        });
    } else {
        forEachListed(list, i, [&](const Index j) {
            pass.interact(i, j, pairGeometry<Dim>(xi, x, j, grid), acc);
        });
    }
}

//! The traversal; a pass with the lane form takes `HostLanes` neighbours at a time on the host.
template <int HostLanes, int Dim, class Pass, class Space, class Rows>
void neighborTraversal(const std::string& label, const NeighborList<Dim, Space>& list,
                       const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                       const Pass& pass, const Rows& row_of, const Index n_rows) {
    Kokkos::parallel_for(
        label, Kokkos::RangePolicy<Space>(0, n_rows), KOKKOS_LAMBDA(const Index k) {
            const Index i = row_of(k);
            typename Pass::Accumulator acc;
            pass.begin(i, acc);
            double xi[Dim];
            for (int d = 0; d < Dim; ++d)
                xi[d] = x(i, d);
            accumulateRow<HostLanes>(list, x, pass, i, xi, acc);
            pass.finish(i, acc);
        });
}
} // namespace Impl

//! Runs `pass` over every row of `list`; `x` holds positions of locals and ghosts.
template <int Dim, class Pass, class Space = ExecSpace>
void neighborParallelFor(const std::string& label, const NeighborList<Dim, Space>& list,
                         const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                         const Pass& pass) {
    Impl::neighborTraversal<BILLOW_PAIR_LANES, Dim>(label, list, x, pass, Impl::AllRows{},
                                                    list.n_query);
}

//! Runs `pass` over the rows listed in `rows` only (e.g. the active particles).
template <int Dim, class Pass, class Space = ExecSpace>
void neighborParallelFor(const std::string& label, const NeighborList<Dim, Space>& list,
                         const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                         const Pass& pass,
                         const Kokkos::View<const Index*, typename Space::memory_space>& rows) {
    Impl::neighborTraversal<BILLOW_PAIR_LANES, Dim>(
        label, list, x, pass, Impl::SelectedRows<Space>{rows}, static_cast<Index>(rows.extent(0)));
}

} // namespace billow
