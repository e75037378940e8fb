//! \brief HydroDriver: the neighbour list's rebuild and refresh, the ghosts a pass over some rows
//! needs, and the driver's sizes.
#include "hydro/HydroDriver.hpp"

#include "Math.hpp"
#include "neighbors/PeriodicLayout.hpp"

namespace billow {

template <int Dim>
void HydroDriver<Dim>::rebuildNeighbors(bool reorder) {
    ScopedRegion region("billow::HydroDriver::rebuildNeighbors");
    if (_box.periodic) {
        const auto x = _particles.x;
        const auto box = _box;
        forEachLocal(
            "billow::HydroDriver::wrap", KOKKOS_LAMBDA(const Index i) {
                for (int d = 0; d < Dim; ++d)
                    x(i, d) = box.wrap(x(i, d), d);
            });
    }
    if (reorder && _comm.size() > 1) {
        _domains.distribute(_particles, _list.pairWork(_particles.nLocal()), _box);
        _ghosts.forget();
        _list.forgetParticles();
    }
    const Index n = _particles.nLocal();
    const double width = searchWidth();

    // Every rank uses the same grid (the box, or all particles' bounding box), so that list
    // rows keyed by ID come out in the same order whatever the decomposition. Along a periodic
    // dimension at least kNearestImageBox search radii long, the grid wraps and pairs are
    // nearest images (no ghost copies); a shorter one, where two images of a particle could
    // lie within reach, keeps a halo of shifted copies one radius wide on either side.
    unsigned wrap = 0;
    kernels::Vec<Dim> lo, hi;
    if (_box.periodic) {
        const PeriodicLayout<Dim> layout = periodicLayout(_box, width);
        wrap = layout.wrap;
        lo = layout.lo;
        hi = layout.hi;
    } else {
        const auto corners = boundingBox<Dim>(_particles.x, n, _comm);
        lo = corners[0];
        hi = corners[1];
        for (int d = 0; d < Dim; ++d)
            hi[d] = hi[d] > lo[d] ? hi[d] + 1e-12 * (hi[d] - lo[d]) : lo[d] + width;
    }
    // Cap cells near the particle count: more cells than particles only costs memory.
    const long max_cells = 4L * nGlobal() + 64;
    const auto grid = CellGrid<Dim>::make(lo, hi, width, max_cells, 2, wrap);
    if (reorder)
        _particles.permuteLocal(cellSort<Dim>(_particles.x, n, grid).sorted);

    _ghosts.plan(_particles, _box, width, _domains.decomposition(), wrap);
    _ghosts.refresh(_particles, _box,
                    FieldBit::Position | FieldBit::SmoothingLength | FieldBit::Id);
    _list.build(_particles.x, _particles.h, n, _particles.nTotal(), grid, _particles.id);
}

template <int Dim>
bool HydroDriver<Dim>::refreshNeighbors() {
    ScopedRegion region("billow::HydroDriver::refreshNeighbors");
    const Index n = _particles.nLocal();
    // Every rank decides alike: a pair's two particles may live on different ranks.
    const double d2_max = _comm.max(_list.largestMove2(_particles.x, n));
    const double margin = 2.0 * math::sqrt(d2_max);
    const Index outgrown = d2_max < 1e300 ? _list.outgrown(_particles.h, n, margin) : 1;
    if (_comm.sum(outgrown) > 0) {
        rebuildNeighbors();
        return true;
    }
    _list.setDisplacement(0.5 * margin);
    refreshGhostPositions();
    return false;
}

template <int Dim>
void HydroDriver<Dim>::refreshGhostPositions() {
    _ghosts.refresh(_particles, _box, FieldBit::Position | FieldBit::SmoothingLength);
}

template <int Dim>
void HydroDriver<Dim>::updateGhostsFor(FieldMask fields, const IndexView<>& rows) {
    const Index n_local = _particles.nLocal();
    _ghosts.forRows(_particles, _box, fields, rows.extent(0),
                    [&](const Kokkos::View<int*, MemSpace>& needed) {
                        _list.flagGhosts(rows, n_local, needed);
                    });
}

template <int Dim>
double HydroDriver<Dim>::searchWidth() const {
    const Index n = _particles.nLocal();
    double h_max = 0.0;
    const auto h = _particles.h;
    if (n > 0) // an empty rank has nothing to search for
        Kokkos::parallel_reduce(
            "billow::HydroDriver::hmax", Kokkos::RangePolicy<ExecSpace>(0, n),
            KOKKOS_LAMBDA(const Index i, double& m) { m = h(i) > m ? h(i) : m; },
            Kokkos::Max<double>(h_max));
    return searchFactor() * _comm.max(h_max);
}

template <int Dim>
std::size_t HydroDriver<Dim>::residentBytes() const {
    return _particles.bytes() + _list.bytes() + _ghosts.bytes();
}

template class HydroDriver<1>;
template class HydroDriver<2>;
template class HydroDriver<3>;

} // namespace billow
