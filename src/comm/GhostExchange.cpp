//! \brief GhostExchange: full and partial ghost updates and their row counts.
#include "comm/GhostExchange.hpp"

#include <vector>

namespace billow {

namespace {

// How many of the allocated fields `fields` names.
template <int Dim>
std::size_t fieldCount(ParticleSet<Dim>& particles, FieldMask fields) {
    std::size_t n = 0;
    particles.forEachView([&](const auto&, FieldMask bit) { n += fields.has(bit) ? 1 : 0; });
    return n;
}

template <class View>
std::size_t bytesOf(const View& view) {
    return view.span() * sizeof(typename View::value_type);
}

} // namespace

template <int Dim>
void GhostExchange<Dim>::plan(const ParticleSet<Dim>& particles, const Box<Dim>& box,
                              const double width, const Decomposition<Dim>& domains,
                              const unsigned nearest_images) {
    _plan = buildHaloPlan(particles, box, width, domains, _comm, nearest_images);
}

template <int Dim>
void GhostExchange<Dim>::refresh(ParticleSet<Dim>& particles, const Box<Dim>& box,
                                 const FieldMask fields) const {
    updateGhosts(particles, box, _plan, fields);
}

template <int Dim>
void GhostExchange<Dim>::forPass(ParticleSet<Dim>& particles, const Box<Dim>& box,
                                 const FieldMask fields) {
    updateGhosts(particles, box, _plan, fields);
    if (_comm.size() > 1) {
        const std::size_t rows = _plan.n_ghost * fieldCount(particles, fields);
        _rows_received += rows;
        _rows_full += rows;
    }
}

template <int Dim>
void GhostExchange<Dim>::forRows(
    ParticleSet<Dim>& particles, const Box<Dim>& box, const FieldMask fields,
    const std::size_t n_rows,
    const std::function<void(const Kokkos::View<int*, MemSpace>&)>& flag_ghosts) {
    if (_comm.size() == 1 || fields.empty()) {
        forPass(particles, box, fields);
        return;
    }
    // A full update when any rank's ghost region is not sized for the plan yet, or when the
    // rows cover over half the particles: they need most ghosts anyway, and the request round
    // would cost more than it saves. The choice is global, as both paths are collective; one
    // reduction (of integers, exact in doubles) decides it.
    const std::vector<double> counts = _comm.sumInRankOrder(
        std::vector<double>{static_cast<double>(n_rows), static_cast<double>(particles.nLocal()),
                            particles.nGhost() != _plan.n_ghost ? 1.0 : 0.0});
    if (counts[2] > 0.0 || 2.0 * counts[0] > counts[1]) {
        forPass(particles, box, fields);
        return;
    }
    Kokkos::View<int*, MemSpace> needed("billow::GhostExchange::neededGhosts", _plan.n_ghost);
    flag_ghosts(needed);
    const HaloSubset subset = haloSubset(_plan, needed);
    updateGhosts(particles, box, _plan, fields, subset);
    const std::size_t fields_sent = fieldCount(particles, fields);
    _rows_received += subset.slot.extent(0) * fields_sent;
    _rows_full += _plan.n_ghost * fields_sent;
}

template <int Dim>
std::size_t GhostExchange<Dim>::bytes() const {
    return bytesOf(_plan.source) + bytesOf(_plan.image);
}

template class GhostExchange<1>;
template class GhostExchange<2>;
template class GhostExchange<3>;

} // namespace billow
