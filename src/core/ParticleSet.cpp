//! \brief Allocation, growth and reordering of the particle store.
#include "core/ParticleSet.hpp"

#include "core/CopyRow.hpp"

#include <stdexcept>
#include <string>

namespace billow {

namespace Impl {

// Room for 25% more ghosts, so that a slowly growing ghost count does not reallocate at every
// rebuild. The margin is on the ghosts alone: locals change only by migration, which sets the
// capacity anew.
Index grownCapacity(Index n_local, Index n_ghost, Index current) {
    const Index needed = n_local + n_ghost;
    return needed <= current ? current : needed + n_ghost / 4 + 16;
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

template <int Dim>
ParticleSet<Dim>::ParticleSet(Index n_local, FieldMask fields, FieldMask ghost_fields)
    : _n_local(n_local), _fields(fields | kCoreFields),
      _ghost_fields(_fields.intersect(ghost_fields | kCoreFields)) {
    x = VectorView<Dim>("billow::x", n_local);
    v = VectorView<Dim>("billow::v", n_local);
    m = ScalarView<>("billow::m", n_local);
    h = ScalarView<>("billow::h", n_local);
    id = Kokkos::View<ParticleId*, MemSpace>("billow::id", n_local);
    for (int k = 0; k < kFieldCount; ++k) {
        const auto f = static_cast<Field>(k);
        if (!has(f))
            continue;
        const std::string label = std::string("billow::") + nameOf(f);
        switch (kindOf(f)) {
        case FieldKind::Scalar:
            _scalars[k] = ScalarView<>(label, n_local);
            break;
        case FieldKind::Vector:
            _vectors[k] = VectorView<Dim>(label, n_local);
            break;
        case FieldKind::Tensor:
            _tensors[k] = TensorView<Dim>(label, n_local);
            break;
        case FieldKind::Integer:
            _integers[k] = IntegerView<>(label, n_local);
            break;
        case FieldKind::Single:
            _singles[k] = SingleView<>(label, n_local);
            break;
        case FieldKind::SingleVector:
            _single_vectors[k] = SingleVectorView<Dim>(label, n_local);
            break;
        case FieldKind::SingleTensor:
            _single_tensors[k] = SingleTensorView<Dim>(label, n_local);
            break;
        }
    }
    _capacity = n_local;
}

template <int Dim>
void ParticleSet<Dim>::allocate(Index capacity) {
    _capacity = capacity;
    forEachView([&](auto& view, FieldMask bit) {
        if (_ghost_fields.has(bit))
            Kokkos::resize(view, capacity);
    });
}

template <int Dim>
void ParticleSet<Dim>::resizeGhosts(Index n_ghost) {
    const Index needed = _n_local + n_ghost;
    if (needed > _capacity)
        allocate(Impl::grownCapacity(_n_local, n_ghost, _capacity));
    _n_ghost = n_ghost;
}

template <int Dim>
void ParticleSet<Dim>::permuteLocal(const IndexView<>& order) {
    const Index n = _n_local;
    forEachView([&](auto& view, FieldMask) { Impl::permuteRows(view, order, n); });
    _n_ghost = 0;
}

template <int Dim>
void ParticleSet<Dim>::resetLocal(Index n_local) {
    _n_local = n_local;
    _n_ghost = 0;
    _capacity = n_local;
}

template <int Dim>
void ParticleSet<Dim>::requireGhostRows(FieldMask fields) const {
    // The core fields always have ghost rows, so a missing one is an optional field.
    for (int k = 0; k < kFieldCount && !_ghost_fields.has(fields); ++k) {
        const auto f = static_cast<Field>(k);
        if (fields.has(f) && !_ghost_fields.has(f))
            throw std::logic_error(std::string("billow: ghosts of ") + nameOf(f) +
                                   (has(f) ? " were asked for, but the scheme gives that field "
                                             "no ghost rows (its ghostFields())"
                                           : " were asked for, but the field is not allocated"));
    }
}

template <int Dim>
void ParticleSet<Dim>::check(Field f, FieldKind kind) const {
    if (!has(f))
        throw std::logic_error(std::string("billow: field ") + nameOf(f) + " was not allocated");
    if (kindOf(f) != kind)
        throw std::logic_error(std::string("billow: field ") + nameOf(f) +
                               " is accessed as the wrong kind");
}

template <int Dim>
const ScalarView<>& ParticleSet<Dim>::scalar(Field f) const {
    check(f, FieldKind::Scalar);
    return _scalars[static_cast<int>(f)];
}

template <int Dim>
const VectorView<Dim>& ParticleSet<Dim>::vector(Field f) const {
    check(f, FieldKind::Vector);
    return _vectors[static_cast<int>(f)];
}

template <int Dim>
const TensorView<Dim>& ParticleSet<Dim>::tensor(Field f) const {
    check(f, FieldKind::Tensor);
    return _tensors[static_cast<int>(f)];
}

template <int Dim>
const IntegerView<>& ParticleSet<Dim>::integer(Field f) const {
    check(f, FieldKind::Integer);
    return _integers[static_cast<int>(f)];
}

template <int Dim>
const SingleView<>& ParticleSet<Dim>::single(Field f) const {
    check(f, FieldKind::Single);
    return _singles[static_cast<int>(f)];
}

template <int Dim>
const SingleVectorView<Dim>& ParticleSet<Dim>::singleVector(Field f) const {
    check(f, FieldKind::SingleVector);
    return _single_vectors[static_cast<int>(f)];
}

template <int Dim>
const SingleTensorView<Dim>& ParticleSet<Dim>::singleTensor(Field f) const {
    check(f, FieldKind::SingleTensor);
    return _single_tensors[static_cast<int>(f)];
}

template class ParticleSet<1>;
template class ParticleSet<2>;
template class ParticleSet<3>;

} // namespace billow
