//! \brief Which rank owns which part of space: recursive coordinate bisection weighted by work.
//!
//! The ranks' domains are the leaves of a tree of axis-aligned cuts. Each cut splits a group of
//! ranks into halves (floor and ceil) along the group's longest side, at the coordinate that
//! gives each half its share of the summed particle weights (the pair work of the last list).
//! The tree is the same on every rank, so ownership and the halo are decided without asking.
#pragma once

#include "comm/Communicator.hpp"
#include "core/Types.hpp"
#include "linalg/Vec.hpp"

#include <vector>

namespace billow {

//! The deck's `parallel` section: how the ranks share the work (ignored on one rank).
struct ParallelOptions {
    double imbalance = 1.1; //!< bisect the domains again when max work / mean work exceeds this
};

//! One node of the cut tree: an inner node cuts along `dim` at `cut` (x < cut goes to `left`);
//! a leaf (left < 0) is rank `rank`'s domain.
struct CutNode {
    int dim = 0;
    double cut = 0.0;
    int left = -1;
    int right = -1;
    int rank = 0;
};

//! The domains of all ranks.
template <int Dim>
class Decomposition {
public:
    //! One domain covering all space: the single-rank decomposition.
    Decomposition();

    //! Bisects [lo, hi] (the box, or the particles' bounding box in an open one) for the
    //! ranks of `comm`, weighting the first `n` particles of `x` by `weight` (one per particle,
    //! host or device). `periodic` keeps the outer faces at lo and hi; otherwise they extend
    //! to infinity, so particles that later leave the bounding box still have an owner.
    static Decomposition bisect(const VectorView<Dim>& x, const ScalarView<>& weight, Index n,
                                const kernels::Vec<Dim>& lo, const kernels::Vec<Dim>& hi,
                                bool periodic, const Communicator& comm);

    //! Number of domains (ranks).
    int size() const { return static_cast<int>(_lo.size()); }
    //! Lower corner of rank r's domain.
    const kernels::Vec<Dim>& lower(int r) const { return _lo[r]; }
    //! Upper corner of rank r's domain (exclusive).
    const kernels::Vec<Dim>& upper(int r) const { return _hi[r]; }
    //! The cut tree on the device, root first.
    const Kokkos::View<CutNode*, MemSpace>& tree() const { return _tree; }

    //! Owner of each of the first `n` positions of `x`.
    IndexView<> owners(const VectorView<Dim>& x, Index n) const;

private:
    std::vector<kernels::Vec<Dim>> _lo, _hi;
    Kokkos::View<CutNode*, MemSpace> _tree;
};

//! The rank whose leaf of `tree` holds position `x`.
template <int Dim, class Tree, class XView>
KOKKOS_INLINE_FUNCTION int ownerOf(const Tree& tree, const XView& x, Index i) {
    int node = 0;
    while (tree(node).left >= 0)
        node = x(i, tree(node).dim) < tree(node).cut ? tree(node).left : tree(node).right;
    return tree(node).rank;
}

} // namespace billow
