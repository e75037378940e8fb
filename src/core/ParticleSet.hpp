//! \brief Particle store: structure-of-arrays Views of local particles followed by ghosts.
//!
//! Indices [0, nLocal()) are the particles this rank owns; [nLocal(), nTotal()) are ghosts,
//! copies of local particles (periodic images, where the box is too short for the search to
//! take nearest images) or, under MPI, of other ranks' particles, filled by the halo step. Kernels
//! read ghosts like any other particle and write only locals.
//!
//! Only the fields a scheme reads from neighbours have ghost rows (`ghostFields()`); the others
//! (accelerations, kicks, step limits, ...) hold the locals alone, so a periodic halo or a
//! rank's border does not pay for them.
#pragma once

#include "core/Fields.hpp"
#include "core/Types.hpp"

#include <array>
#include <cstddef>

namespace billow {

//! Dim x Dim doubles per particle (gradients, matrices).
template <int Dim, class Space = MemSpace>
using TensorView = Kokkos::View<double* [Dim][Dim], Space>;
//! One int per particle (time bins, flags).
template <class Space = MemSpace>
using IntegerView = Kokkos::View<int*, Space>;
//! One float per particle: a derived quantity (FieldKind::Single).
template <class Space = MemSpace>
using SingleView = Kokkos::View<float*, Space>;
//! Dim floats per particle: a derived vector (FieldKind::SingleVector).
template <int Dim, class Space = MemSpace>
using SingleVectorView = Kokkos::View<float* [Dim], Space>;
//! Dim x Dim floats per particle: a derived matrix (FieldKind::SingleTensor).
template <int Dim, class Space = MemSpace>
using SingleTensorView = Kokkos::View<float* [Dim][Dim], Space>;

//! Structure of arrays for one particle species in Dim dimensions.
template <int Dim>
class ParticleSet {
public:
    //! Allocates `n_local` particles with the core fields and the optional fields in `fields`,
    //! of which those in `ghost_fields` (and the core fields) will have ghost rows.
    explicit ParticleSet(Index n_local, FieldMask fields = kCoreFields,
                         FieldMask ghost_fields = kAllFields);

    //! Number of particles owned by this rank.
    Index nLocal() const { return _n_local; }
    //! Number of ghost particles after the locals.
    Index nGhost() const { return _n_ghost; }
    //! Locals plus ghosts.
    Index nTotal() const { return _n_local + _n_ghost; }
    //! Fields this set holds.
    FieldMask fields() const { return _fields; }
    //! Whether an optional field is allocated.
    bool has(Field f) const { return _fields.has(f); }
    //! Fields with ghost rows: the core fields and the allocated ones of the constructor's
    //! `ghost_fields`. The others have nLocal() rows.
    FieldMask ghostFields() const { return _ghost_fields; }
    //! Throws std::logic_error naming the first of `fields` without ghost rows: a pass that
    //! reads a field from neighbours must be listed in the scheme's ghost fields.
    void requireGhostRows(FieldMask fields) const;

    //! Sets the number of ghosts, growing storage (and keeping local data) when needed.
    void resizeGhosts(Index n_ghost);
    //! Reorders the local particles: new particle k is old particle `order(k)`. Drops ghosts.
    void permuteLocal(const IndexView<>& order);
    //! Declares `n_local` locals and no ghosts after a caller (migration) replaced every View,
    //! through forEachView, with one of exactly `n_local` rows.
    void resetLocal(Index n_local);

    //! Positions.
    VectorView<Dim> x;
    //! Velocities.
    VectorView<Dim> v;
    //! Masses.
    ScalarView<> m;
    //! Smoothing lengths (half the kernel support radius).
    ScalarView<> h;
    //! Global IDs.
    Kokkos::View<ParticleId*, MemSpace> id;

    //! An optional scalar field; these throw std::logic_error if the field was not allocated
    //! or is of another kind.
    const ScalarView<>& scalar(Field f) const;
    //! An optional vector field.
    const VectorView<Dim>& vector(Field f) const;
    //! An optional tensor field.
    const TensorView<Dim>& tensor(Field f) const;
    //! An optional integer field.
    const IntegerView<>& integer(Field f) const;
    //! An optional scalar field held in float.
    const SingleView<>& single(Field f) const;
    //! An optional vector field held in float.
    const SingleVectorView<Dim>& singleVector(Field f) const;
    //! An optional tensor field held in float.
    const SingleTensorView<Dim>& singleTensor(Field f) const;

    //! Calls `visit(view, bit)` for every allocated View (core and optional), with the mask
    //! bit that names it: the one loop behind growth, reordering and ghost copies.
    template <class Visit>
    void forEachView(const Visit& visit) {
        visit(x, FieldMask(FieldBit::Position));
        visit(v, FieldMask(FieldBit::Velocity));
        visit(m, FieldMask(FieldBit::Mass));
        visit(h, FieldMask(FieldBit::SmoothingLength));
        visit(id, FieldMask(FieldBit::Id));
        visitOptional(*this, [&](auto& view, Field f) { visit(view, FieldMask(f)); });
    }

    //! Calls `visit(view, field)` for every allocated optional field, read-only.
    template <class Visit>
    void forEachOptionalView(const Visit& visit) const {
        visitOptional(*this, visit);
    }

    //! Bytes every allocated field keeps (locals and ghosts, at the current capacity).
    std::size_t bytes() const {
        std::size_t n = bytesOf(x) + bytesOf(v) + bytesOf(m) + bytesOf(h) + bytesOf(id);
        forEachOptionalView([&](const auto& view, Field) { n += bytesOf(view); });
        return n;
    }

private:
    template <class View>
    static std::size_t bytesOf(const View& view) {
        return view.span() * sizeof(typename View::value_type);
    }

    // The kind switch shared by the const and non-const visitors.
    template <class Self, class Visit>
    static void visitOptional(Self& self, const Visit& visit) {
        for (int k = 0; k < kFieldCount; ++k) {
            const auto f = static_cast<Field>(k);
            if (!self.has(f))
                continue;
            switch (kindOf(f)) {
            case FieldKind::Scalar:
                visit(self._scalars[k], f);
                break;
            case FieldKind::Vector:
                visit(self._vectors[k], f);
                break;
            case FieldKind::Tensor:
                visit(self._tensors[k], f);
                break;
            case FieldKind::Integer:
                visit(self._integers[k], f);
                break;
            case FieldKind::Single:
                visit(self._singles[k], f);
                break;
            case FieldKind::SingleVector:
                visit(self._single_vectors[k], f);
                break;
            case FieldKind::SingleTensor:
                visit(self._single_tensors[k], f);
                break;
            }
        }
    }

    void allocate(Index capacity);
    void check(Field f, FieldKind kind) const;

    Index _n_local = 0;
    Index _n_ghost = 0;
    Index _capacity = 0;
    FieldMask _fields;
    FieldMask _ghost_fields;
    std::array<ScalarView<>, kFieldCount> _scalars;
    std::array<VectorView<Dim>, kFieldCount> _vectors;
    std::array<TensorView<Dim>, kFieldCount> _tensors;
    std::array<IntegerView<>, kFieldCount> _integers;
    std::array<SingleView<>, kFieldCount> _singles;
    std::array<SingleVectorView<Dim>, kFieldCount> _single_vectors;
    std::array<SingleTensorView<Dim>, kFieldCount> _single_tensors;
};

} // namespace billow
