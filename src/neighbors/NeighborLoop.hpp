//! \brief The one generic neighbour traversal every pass runs through (gather form).
//!
//! Particle i accumulates over its list in registers and writes only itself: deterministic and
//! free of atomics. A pass supplies Accumulator, begin(i, acc), interact(i, j, pair, acc) and
//! finish(i, acc); it never writes a loop of its own.
#pragma once

#include "Math.hpp"
#include "Pair.hpp"
#include "neighbors/NeighborList.hpp"

#include <string>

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

template <int Dim, class Pass, class Space, class Rows>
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
            forEachListed(list, i, [&](const Index j) {
                kernels::PairGeometry<Dim> pair;
                pair.r2 = 0.0;
                for (int d = 0; d < Dim; ++d) {
                    pair.dx[d] = xi[d] - x(j, d);
                    pair.r2 += pair.dx[d] * pair.dx[d];
                }
                pair.r = math::sqrt(pair.r2);
                pass.interact(i, j, pair, acc);
            });
            pass.finish(i, acc);
        });
}
} // namespace Impl

//! Runs `pass` over every row of `list`; `x` holds positions of locals and ghosts.
template <int Dim, class Pass, class Space = ExecSpace>
void neighborParallelFor(const std::string& label, const NeighborList<Dim, Space>& list,
                         const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                         const Pass& pass) {
    Impl::neighborTraversal<Dim>(label, list, x, pass, Impl::AllRows{}, list.n_query);
}

//! Runs `pass` over the rows listed in `rows` only (e.g. the active particles).
template <int Dim, class Pass, class Space = ExecSpace>
void neighborParallelFor(const std::string& label, const NeighborList<Dim, Space>& list,
                         const Kokkos::View<double* [Dim], typename Space::memory_space>& x,
                         const Pass& pass,
                         const Kokkos::View<const Index*, typename Space::memory_space>& rows) {
    Impl::neighborTraversal<Dim>(label, list, x, pass, Impl::SelectedRows<Space>{rows},
                                 static_cast<Index>(rows.extent(0)));
}

} // namespace billow
