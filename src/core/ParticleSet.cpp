//! \brief Allocation, growth and reordering of the particle store.
#include "core/ParticleSet.hpp"

#include "core/CopyRow.hpp"

#include <stdexcept>

namespace billow {

namespace Impl {

// Grows by 25% so that a slowly growing ghost count does not reallocate every step.
Index grownCapacity(Index needed, Index current) {
    return needed <= current ? current : needed + needed / 4 + 16;
}

template <class View>
void permuteRows(View& view, const IndexView<>& order, Index n) {
    View out(Kokkos::view_alloc(view.label(), Kokkos::WithoutInitializing), view.extent(0));
    const View in = view;
    Kokkos::parallel_for(
        "billow::ParticleSet::permute", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index k) { copyRow(out, k, in, order(k)); });
    view = out;
}

} // namespace Impl

std::string fieldName(ScalarField f) {
    switch (f) {
    case ScalarField::InternalEnergy:
        return "InternalEnergy";
    case ScalarField::Density:
        return "Density";
    case ScalarField::Pressure:
        return "Pressure";
    default:
        return "?";
    }
}

template <int Dim>
ParticleSet<Dim>::ParticleSet(Index n_local, FieldMask fields)
    : _n_local(n_local), _fields(fields | kCoreFields) {
    allocate(n_local);
}

template <int Dim>
void ParticleSet<Dim>::allocate(Index capacity) {
    _capacity = capacity;
    if (!x.is_allocated()) {
        x = VectorView<Dim>("billow::x", capacity);
        v = VectorView<Dim>("billow::v", capacity);
        m = ScalarView<>("billow::m", capacity);
        h = ScalarView<>("billow::h", capacity);
        id = Kokkos::View<ParticleId*, MemSpace>("billow::id", capacity);
        for (int f = 0; f < static_cast<int>(ScalarField::Count); ++f) {
            const auto field = static_cast<ScalarField>(f);
            if (has(field))
                _scalars[f] = ScalarView<>("billow::" + fieldName(field), capacity);
        }
        return;
    }
    Kokkos::resize(x, capacity);
    Kokkos::resize(v, capacity);
    Kokkos::resize(m, capacity);
    Kokkos::resize(h, capacity);
    Kokkos::resize(id, capacity);
    for (auto& s : _scalars)
        if (s.is_allocated())
            Kokkos::resize(s, capacity);
}

template <int Dim>
void ParticleSet<Dim>::resizeGhosts(Index n_ghost) {
    const Index needed = _n_local + n_ghost;
    if (needed > _capacity)
        allocate(Impl::grownCapacity(needed, _capacity));
    _n_ghost = n_ghost;
}

template <int Dim>
void ParticleSet<Dim>::permuteLocal(const IndexView<>& order) {
    Impl::permuteRows(x, order, _n_local);
    Impl::permuteRows(v, order, _n_local);
    Impl::permuteRows(m, order, _n_local);
    Impl::permuteRows(h, order, _n_local);
    Impl::permuteRows(id, order, _n_local);
    for (auto& s : _scalars)
        if (s.is_allocated())
            Impl::permuteRows(s, order, _n_local);
    _n_ghost = 0;
}

template <int Dim>
const ScalarView<>& ParticleSet<Dim>::scalar(ScalarField f) const {
    if (!has(f))
        throw std::logic_error("billow: field " + fieldName(f) + " was not allocated");
    return _scalars[static_cast<int>(f)];
}

template class ParticleSet<1>;
template class ParticleSet<2>;
template class ParticleSet<3>;

} // namespace billow
