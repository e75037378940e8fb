//! \brief Recursive coordinate bisection: the cuts, found by bisecting on the summed weights.
#include "comm/Decomposition.hpp"

#include <limits>

namespace billow {

namespace {

// A node being built: the ranks [r0, r1) it holds and its region.
template <int Dim>
struct Group {
    int r0, r1;
    kernels::Vec<Dim> lo, hi;
};

// Bisection steps on a cut coordinate: 2^-60 of the extent is below a double's resolution.
constexpr int kCutIterations = 60;

} // namespace

template <int Dim>
Decomposition<Dim>::Decomposition() {
    kernels::Vec<Dim> lo, hi;
    for (int d = 0; d < Dim; ++d) {
        lo[d] = -std::numeric_limits<double>::infinity();
        hi[d] = std::numeric_limits<double>::infinity();
    }
    _lo.push_back(lo);
    _hi.push_back(hi);
    _tree = Kokkos::View<CutNode*, MemSpace>("billow::Decomposition::tree", 1);
    const auto tree = Kokkos::create_mirror_view(_tree);
    tree(0) = CutNode{}; // a leaf: rank 0 owns everything
    Kokkos::deep_copy(_tree, tree);
}

template <int Dim>
Decomposition<Dim>
Decomposition<Dim>::bisect(const VectorView<Dim>& x_device, const ScalarView<>& weight_device,
                           Index n, const kernels::Vec<Dim>& lo, const kernels::Vec<Dim>& hi,
                           bool periodic, const Communicator& comm) {
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x_device);
    const auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), weight_device);
    const int ranks = comm.size();

    std::vector<CutNode> nodes(1);
    std::vector<Group<Dim>> groups{{0, ranks, lo, hi}};
    std::vector<int> node_of(n, 0); // the tree node each particle is in, level by level
    std::vector<int> open{0};       // nodes still holding more than one rank
    if (ranks == 1)
        open.clear();
    while (!open.empty()) {
        const std::size_t k_open = open.size();
        std::vector<int> slot(nodes.size(), -1);
        std::vector<double> a(k_open), b(k_open), share(k_open);
        for (std::size_t k = 0; k < k_open; ++k) {
            const auto& g = groups[open[k]];
            int dim = 0;
            for (int d = 1; d < Dim; ++d)
                if (g.hi[d] - g.lo[d] > g.hi[dim] - g.lo[dim])
                    dim = d;
            nodes[open[k]].dim = dim;
            slot[open[k]] = static_cast<int>(k);
            share[k] = double((g.r1 - g.r0) / 2) / (g.r1 - g.r0);
            a[k] = g.lo[dim];
            b[k] = g.hi[dim];
        }
        // Summed in rank order, so every rank finds the same cuts.
        std::vector<double> local(k_open, 0.0);
        for (Index i = 0; i < n; ++i)
            if (slot[node_of[i]] >= 0)
                local[slot[node_of[i]]] += w(i);
        const std::vector<double> total = comm.sumInRankOrder(local);
        for (int it = 0; it < kCutIterations; ++it) {
            std::vector<double> below(k_open, 0.0);
            for (Index i = 0; i < n; ++i) {
                const int k = slot[node_of[i]];
                if (k >= 0 && x(i, nodes[node_of[i]].dim) < 0.5 * (a[k] + b[k]))
                    below[k] += w(i);
            }
            const std::vector<double> sum = comm.sumInRankOrder(below);
            for (std::size_t k = 0; k < k_open; ++k)
                (sum[k] < share[k] * total[k] ? a[k] : b[k]) = 0.5 * (a[k] + b[k]);
        }
        std::vector<int> next;
        for (std::size_t k = 0; k < k_open; ++k) {
            const int parent = open[k];
            const Group<Dim> g = groups[parent];
            const int dim = nodes[parent].dim;
            const double cut = 0.5 * (a[k] + b[k]);
            const int middle = g.r0 + (g.r1 - g.r0) / 2;
            Group<Dim> left = g, right = g;
            left.r1 = middle;
            left.hi[dim] = cut;
            right.r0 = middle;
            right.lo[dim] = cut;
            nodes[parent].cut = cut;
            nodes[parent].left = static_cast<int>(nodes.size());
            nodes[parent].right = static_cast<int>(nodes.size() + 1);
            for (const auto& child : {left, right}) {
                CutNode leaf;
                leaf.rank = child.r0;
                if (child.r1 - child.r0 > 1)
                    next.push_back(static_cast<int>(nodes.size()));
                nodes.push_back(leaf);
                groups.push_back(child);
            }
        }
        for (Index i = 0; i < n; ++i) {
            const CutNode& node = nodes[node_of[i]];
            if (node.left >= 0)
                node_of[i] = x(i, node.dim) < node.cut ? node.left : node.right;
        }
        open = next;
    }

    Decomposition out;
    out._lo.assign(ranks, lo);
    out._hi.assign(ranks, hi);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        if (nodes[k].left >= 0)
            continue;
        const auto& g = groups[k];
        for (int d = 0; d < Dim; ++d) {
            // Open boxes: the outermost domains reach to infinity.
            const bool outer_lo = g.lo[d] == lo[d], outer_hi = g.hi[d] == hi[d];
            out._lo[g.r0][d] =
                outer_lo && !periodic ? -std::numeric_limits<double>::infinity() : g.lo[d];
            out._hi[g.r0][d] =
                outer_hi && !periodic ? std::numeric_limits<double>::infinity() : g.hi[d];
        }
    }
    out._tree = Kokkos::View<CutNode*, MemSpace>("billow::Decomposition::tree", nodes.size());
    const auto tree = Kokkos::create_mirror_view(out._tree);
    for (std::size_t k = 0; k < nodes.size(); ++k)
        tree(k) = nodes[k];
    Kokkos::deep_copy(out._tree, tree);
    return out;
}

template <int Dim>
IndexView<> Decomposition<Dim>::owners(const VectorView<Dim>& x, Index n) const {
    IndexView<> owner("billow::Decomposition::owner", n);
    const auto tree = _tree;
    Kokkos::parallel_for(
        "billow::Decomposition::owners", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i) { owner(i) = ownerOf<Dim>(tree, x, i); });
    ExecSpace().fence();
    return owner;
}

template class Decomposition<1>;
template class Decomposition<2>;
template class Decomposition<3>;

} // namespace billow
