//! \brief What a pass reads from neighbours, from its own declaration: each pass functor's
//! bind(fields) names, for each of its Views, the particle field it is and whether it is read at
//! neighbours j too (`neighbours`: its ghost rows must be current) or at i only (`own`: read or
//! written for the row's particle). The driver wires the Views from it (bindFields), refreshes
//! exactly the declared neighbour fields before the pass (neighbourFields), and the scheme's
//! ghost rows are their union.
//!
//! With BILLOW_CHECK_PASS_READS an `own` View spans the locals alone, so a pass that reads a
//! neighbour through a field it did not declare stops with Kokkos' bounds error wherever that
//! neighbour is a ghost.
#pragma once

#include "core/Fields.hpp"
#include "core/ParticleSet.hpp"

//! Set in Debug builds on a bounds-checked Kokkos (scripts/setup's Serial Kokkos, which the
//! sanitizer build uses): Views then check every index. Host back ends only: a device's
//! default layout (LayoutLeft) has no View type for the locals' rows of a vector field.
#if defined(KOKKOS_ENABLE_DEBUG_BOUNDS_CHECK) && !defined(NDEBUG) &&                               \
    !defined(KOKKOS_ENABLE_CUDA) && !defined(KOKKOS_ENABLE_HIP)
#define BILLOW_CHECK_PASS_READS 1
#endif

#include <type_traits>
#include <utility>

namespace billow {

//! The names a pass' bind() gives its fields: every core field and every optional field.
struct PassFieldNames {
    static constexpr FieldBit Position = FieldBit::Position;               //!< x
    static constexpr FieldBit Velocity = FieldBit::Velocity;               //!< v
    static constexpr FieldBit Mass = FieldBit::Mass;                       //!< m
    static constexpr FieldBit SmoothingLength = FieldBit::SmoothingLength; //!< h
    static constexpr FieldBit Id = FieldBit::Id;                           //!< particle IDs
#define BILLOW_PASS_FIELD_NAME(name, kind, label) static constexpr Field name = Field::name;
    BILLOW_OPTIONAL_FIELDS(BILLOW_PASS_FIELD_NAME)
#undef BILLOW_PASS_FIELD_NAME
};

//! Collects the fields a pass declares it reads from neighbours.
class NeighbourFieldCollector : public PassFieldNames {
public:
    //! A field read at neighbours.
    template <class View, class Name>
    void neighbours(View&, Name field) {
        _mask = _mask | FieldMask(field);
    }
    //! A field read or written at i only.
    template <class View, class Name>
    void own(View&, Name) {}
    //! The scheme's evolved thermal variable (its name does not matter here).
    Field thermal() const { return Field::InternalEnergy; }
    //! The fields declared so far.
    FieldMask mask() const { return _mask; }

private:
    FieldMask _mask;
};

//! The fields `pass` reads from neighbours: those its bind() declares so.
template <class Pass>
FieldMask neighbourFields(const Pass& pass) {
    Pass copy = pass; // bind() takes its Views by reference; the collector leaves them be
    NeighbourFieldCollector collector;
    copy.bind(collector);
    return collector.mask();
}

//! The fields a pass of type `Pass` reads from neighbours.
template <class Pass>
FieldMask neighbourFields() {
    return neighbourFields(Pass{});
}

//! Sets each View a pass' bind() names from a particle set.
template <int Dim>
class FieldBinder : public PassFieldNames {
public:
    //! Binds to `particles`; `thermal` is the scheme's evolved thermal variable.
    FieldBinder(const ParticleSet<Dim>& particles, Field thermal)
        : _p(particles), _thermal(thermal) {}

    //! A field read at neighbours: every row, locals and ghosts.
    template <class View, class Name>
    void neighbours(View& view, Name field) {
        view = fieldView<View>(field);
    }
    //! A field read or written at i only: under BILLOW_CHECK_PASS_READS the locals' rows alone.
    template <class View, class Name>
    void own(View& view, Name field) {
#ifdef BILLOW_CHECK_PASS_READS
        view = localRows(fieldView<View>(field));
#else
        view = fieldView<View>(field);
#endif
    }
    //! The scheme's evolved thermal variable.
    Field thermal() const {
        return _thermal;
    }

private:
    template <class View>
    View fieldView(FieldBit bit) const {
        if constexpr (View::rank == 2)
            return bit == FieldBit::Position ? View(_p.x) : View(_p.v);
        else if constexpr (std::is_same_v<std::remove_const_t<typename View::value_type>,
                                          ParticleId>)
            return _p.id;
        else
            return bit == FieldBit::Mass ? View(_p.m) : View(_p.h);
    }

    template <class View>
    View fieldView(Field field) const {
        using Value = std::remove_const_t<typename View::value_type>;
        constexpr int rank = View::rank;
        if constexpr (std::is_same_v<Value, int>)
            return _p.integer(field);
        else if constexpr (std::is_same_v<Value, float>) {
            if constexpr (rank == 1)
                return _p.single(field);
            else if constexpr (rank == 2)
                return _p.singleVector(field);
            else
                return _p.singleTensor(field);
        } else {
            if constexpr (rank == 1)
                return _p.scalar(field);
            else if constexpr (rank == 2)
                return _p.vector(field);
            else
                return _p.tensor(field);
        }
    }

#ifdef BILLOW_CHECK_PASS_READS
    // The first nLocal() rows of `view`.
    template <class View>
    auto localRows(const View& view) const {
        const auto rows = std::make_pair(0, static_cast<int>(_p.nLocal()));
        if constexpr (View::rank == 1)
            return Kokkos::subview(view, rows);
        else if constexpr (View::rank == 2)
            return Kokkos::subview(view, rows, Kokkos::ALL);
        else
            return Kokkos::subview(view, rows, Kokkos::ALL, Kokkos::ALL);
    }
#endif

    const ParticleSet<Dim>& _p;
    Field _thermal;
};

//! Sets every View of `pass` that its bind() names from `particles`.
template <int Dim, class Pass>
void bindFields(Pass& pass, const ParticleSet<Dim>& particles, Field thermal) {
    FieldBinder<Dim> binder(particles, thermal);
    pass.bind(binder);
}

} // namespace billow
