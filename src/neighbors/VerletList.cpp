//! \brief VerletList: building, reusing and describing the neighbour list.
#include "neighbors/VerletList.hpp"

#include <utility>

namespace billow {

template <int Dim>
void VerletList<Dim>::build(const VectorView<Dim>& x, const ScalarView<>& h, const Index n_local,
                            const Index n_total, const CellGrid<Dim>& grid,
                            const Kokkos::View<const ParticleId*, MemSpace>& ids) {
    const double factor = searchFactor();
    _list = {}; // freed before the new list is built, which needs as much again
    {
        // Held for the build only: afterwards a local's radius is factor h_built.
        ScalarView<> radius("billow::VerletList::radius", n_total);
        Kokkos::parallel_for(
            "billow::VerletList::radius", Kokkos::RangePolicy<ExecSpace>(0, n_total),
            KOKKOS_LAMBDA(const Index i) { radius(i) = factor * h(i); });
        _list =
            buildNeighborList<Dim>(x, radius, n_local, n_total, grid, _criterion, ids, _storage);
    }
    _x_built = VectorView<Dim>();
    if (_list.storage != NeighborStorage::Cells) {
        _x_built = VectorView<Dim>("billow::VerletList::xBuilt", n_local);
        Kokkos::deep_copy(_x_built, Kokkos::subview(x, std::make_pair(0, n_local), Kokkos::ALL));
    }
    _current = true;
    _h_built = ScalarView<>("billow::VerletList::hBuilt", n_local);
    Kokkos::deep_copy(_h_built, Kokkos::subview(h, std::make_pair(0, n_local)));
    _displacement = 0.0;
}

template <int Dim>
void VerletList<Dim>::forgetParticles() {
    _x_built = VectorView<Dim>();
    _current = false;
}

template <int Dim>
double VerletList<Dim>::largestMove2(const VectorView<Dim>& x, const Index n) const {
    if (!_current)
        return 1e300;
    const auto x0 = _x_built;
    const auto list = _list;
    const bool cells = list.storage == NeighborStorage::Cells;
    double d2_max = 0.0;
    Kokkos::parallel_reduce(
        "billow::VerletList::displacement", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, double& m) {
            double d2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                const double built = cells ? list.xs(list.row_place(i), d) : x0(i, d);
                d2 += (x(i, d) - built) * (x(i, d) - built);
            }
            m = d2 > m ? d2 : m;
        },
        Kokkos::Max<double>(d2_max));
    return d2_max;
}

template <int Dim>
Index VerletList<Dim>::outgrown(const ScalarView<>& h, const Index n, const double margin) const {
    const auto h_built = _h_built;
    const double factor = searchFactor();
    Index count = 0;
    Kokkos::parallel_reduce(
        "billow::VerletList::outgrown", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, Index& bad) {
            // factor h_built(i) is the radius the list was built with, to the bit.
            bad += 2.0 * h(i) + margin > factor * h_built(i) ? 1 : 0;
        },
        count);
    return count;
}

template <int Dim>
VectorView<Dim> VerletList<Dim>::buildPositions() const {
    if (_list.storage != NeighborStorage::Cells)
        return _x_built;
    VectorView<Dim> built("billow::VerletList::buildPositions", _list.n_query);
    const auto list = _list;
    Kokkos::parallel_for(
        "billow::VerletList::buildPositions", Kokkos::RangePolicy<ExecSpace>(0, built.extent(0)),
        KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d)
                built(i, d) = list.xs(list.row_place(i), d);
        });
    return built;
}

template <int Dim>
ScalarView<> VerletList<Dim>::pairWork(const Index n) const {
    ScalarView<> weight("billow::VerletList::weight", n);
    const bool listed = _list.n_query == n && n > 0;
    const auto list = _list;
    Kokkos::parallel_for(
        "billow::VerletList::weight", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i) {
            weight(i) = 1.0 + (listed ? double(rowWork(list, i)) : 0.0);
        });
    return weight;
}

template <int Dim>
void VerletList<Dim>::flagGhosts(const IndexView<>& rows, const Index n_local,
                                 const Kokkos::View<int*, MemSpace>& needed) const {
    const auto list = _list;
    Kokkos::parallel_for(
        "billow::VerletList::flagGhosts", Kokkos::RangePolicy<ExecSpace>(0, rows.extent(0)),
        KOKKOS_LAMBDA(const Index k) {
            const auto flag = [&](const Index j) {
                if (j >= n_local)
                    Kokkos::atomic_exchange(&needed(j - n_local), 1);
            };
            forEachListed(list, rows(k), flag);
        });
    ExecSpace().fence();
}

namespace {
template <class View>
std::size_t bytesOf(const View& view) {
    return view.span() * sizeof(typename View::value_type);
}
} // namespace

template <int Dim>
std::size_t VerletList<Dim>::bytes() const {
    return _list.bytes() + bytesOf(_x_built) + bytesOf(_h_built);
}

template class VerletList<1>;
template class VerletList<2>;
template class VerletList<3>;

} // namespace billow
