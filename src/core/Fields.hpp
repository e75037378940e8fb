//! \brief The per-particle fields: the core ones every particle has, the optional ones a scheme
//! asks for, and the mask that names a set of them (what to allocate, what a pass reads from
//! ghosts).
//!
//! Adding an optional field is one line in BILLOW_OPTIONAL_FIELDS: storage, reordering, ghost
//! copies and snapshot output all loop over the table.
#pragma once

#include <cstdint>

namespace billow {

//! How an optional field is stored per particle.
//!
//! The Single kinds hold a quantity in float that every step derives anew from the evolved state
//! (density, pressure, gradients, switches), as SWIFT and Gadget do: half the memory, and the
//! passes still compute and sum in double. The evolved state (x, v, m, h, the thermal variable,
//! the kicks) and the sums a pass writes for the integrator (accelerations, rates, reactions)
//! stay in double, so conservation holds to double round-off: both sides of a pair read the
//! same stored values, whatever their precision. One derived field stays double for that same
//! reason: SPH's physical-viscosity gradient (ViscousVelocityGradient), whose heating
//! S_i : G_i / rho_i is the pair forces' work only with the very G the forces use.
enum class FieldKind {
    Scalar,       //!< one double: View<double*>
    Vector,       //!< Dim doubles: View<double*[Dim]>
    Tensor,       //!< Dim x Dim doubles: View<double*[Dim][Dim]>
    Integer,      //!< one int: View<int*>
    Single,       //!< one float: View<float*>
    SingleVector, //!< Dim floats: View<float*[Dim]>
    SingleTensor  //!< Dim x Dim floats: View<float*[Dim][Dim]>
};

// One entry per optional field: X(enumerator, kind, snapshot dataset name).
#define BILLOW_OPTIONAL_FIELDS(X)                                                                  \
    X(InternalEnergy, Scalar, "InternalEnergy")                                                    \
    X(Density, Single, "Density")                                                                  \
    X(Pressure, Single, "Pressure")                                                                \
    X(Entropy, Scalar, "Entropy")                                                                  \
    X(SoundSpeed, Single, "SoundSpeed")                                                            \
    X(Omega, Single, "GradHTerm")                                                                  \
    X(Acceleration, Vector, "Acceleration")                                                        \
    X(ThermalRate, Scalar, "ThermalRate")                                                          \
    X(KickVelocity, Vector, "KickVelocity")                                                        \
    X(KickThermal, Scalar, "KickThermal")                                                          \
    X(SignalVelocity, Single, "SignalVelocity")                                                    \
    X(TimeStepLimit, Scalar, "TimeStepLimit")                                                      \
    X(StepBegin, Integer, "StepBegin")                                                             \
    X(StepEnd, Integer, "StepEnd")                                                                 \
    X(VelocityDivergence, Single, "VelocityDivergence")                                            \
    X(PreviousDivergence, Single, "PreviousVelocityDivergence")                                    \
    X(VelocityCurl, Single, "VelocityCurl")                                                        \
    X(BalsaraSwitch, Single, "BalsaraSwitch")                                                      \
    X(ViscosityAlpha, Single, "ViscosityAlpha")                                                    \
    X(ConductivityAlpha, Single, "ConductivityAlpha")                                              \
    X(TotalEnergy, Scalar, "SpecificTotalEnergy")                                                  \
    X(GradientMatrix, SingleTensor, "GradientMatrix")                                              \
    X(ConditionNumber, Single, "ConditionNumber")                                                  \
    X(DensityGradient, SingleVector, "DensityGradient")                                            \
    X(PressureGradient, SingleVector, "PressureGradient")                                          \
    X(VelocityGradient, SingleTensor, "VelocityGradient")                                          \
    X(ViscousVelocityGradient, Tensor, "ViscousVelocityGradient")                                  \
    X(EvaluatedAt, Integer, "EvaluatedAt")                                                         \
    X(EvaluatedStep, Integer, "EvaluatedStep")                                                     \
    X(ClosingImpulse, Vector, "ClosingReactionMomentum")                                           \
    X(ClosingEnergy, Scalar, "ClosingReactionEnergy")                                              \
    X(OpeningImpulse, Vector, "OpeningReactionMomentum")                                           \
    X(OpeningEnergy, Scalar, "OpeningReactionEnergy")                                              \
    X(DiffusionTimeStep, Scalar, "ViscousDiffusionTimeStep")

//! Optional fields; positions, velocities, masses, h and IDs are always present.
enum class Field : int {
#define BILLOW_FIELD_ENUMERATOR(name, kind, label) name,
    BILLOW_OPTIONAL_FIELDS(BILLOW_FIELD_ENUMERATOR)
#undef BILLOW_FIELD_ENUMERATOR
        Count //!< number of optional fields (not a field)
};

//! Number of optional fields.
constexpr int kFieldCount = static_cast<int>(Field::Count);

//! Storage kind of an optional field.
constexpr FieldKind kindOf(Field f) {
    constexpr FieldKind kinds[] = {
#define BILLOW_FIELD_KIND(name, kind, label) FieldKind::kind,
        BILLOW_OPTIONAL_FIELDS(BILLOW_FIELD_KIND)
#undef BILLOW_FIELD_KIND
    };
    return kinds[static_cast<int>(f)];
}

//! Dataset name of an optional field in snapshots.
constexpr const char* nameOf(Field f) {
    constexpr const char* names[] = {
#define BILLOW_FIELD_NAME(name, kind, label) label,
        BILLOW_OPTIONAL_FIELDS(BILLOW_FIELD_NAME)
#undef BILLOW_FIELD_NAME
    };
    return names[static_cast<int>(f)];
}

//! The core fields, as mask bits.
enum class FieldBit : std::uint64_t {
    Position = 1u << 0,
    Velocity = 1u << 1,
    Mass = 1u << 2,
    SmoothingLength = 1u << 3,
    Id = 1u << 4,
};

//! A set of core and optional fields.
class FieldMask {
public:
    constexpr FieldMask() = default;
    //! A mask with one core field.
    constexpr FieldMask(FieldBit b) : _bits(static_cast<std::uint64_t>(b)) {}
    //! A mask with one optional field.
    constexpr FieldMask(Field f) : _bits(std::uint64_t{1} << (kCoreBits + static_cast<int>(f))) {}
    //! Union.
    constexpr FieldMask unite(FieldMask o) const { return FieldMask(_bits | o._bits); }
    //! Whether every field of `o` is in this mask.
    constexpr bool has(FieldMask o) const { return (_bits & o._bits) == o._bits; }
    //! Whether no field is set.
    constexpr bool empty() const { return _bits == 0; }
    //! The fields in both masks.
    constexpr FieldMask intersect(FieldMask o) const { return FieldMask(_bits & o._bits); }
    //! Every core and optional field.
    static constexpr FieldMask all() {
        constexpr int bits = kCoreBits + kFieldCount;
        return FieldMask(bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits % 64) - 1);
    }

private:
    static constexpr int kCoreBits = 5;
    static_assert(kCoreBits + kFieldCount <= 64, "FieldMask holds at most 59 optional fields");
    constexpr explicit FieldMask(std::uint64_t bits) : _bits(bits) {}
    std::uint64_t _bits = 0;
};

//! Union of masks.
constexpr FieldMask operator|(FieldMask a, FieldMask b) {
    return a.unite(b);
}
// With only enumerations as operands the language considers only overloads that take those
// enumeration types, so each pairing is spelled out.
//! Union of two core fields.
constexpr FieldMask operator|(FieldBit a, FieldBit b) {
    return FieldMask(a).unite(b);
}
//! Union of a core and an optional field.
constexpr FieldMask operator|(FieldBit a, Field b) {
    return FieldMask(a).unite(b);
}
//! Union of an optional and a core field.
constexpr FieldMask operator|(Field a, FieldBit b) {
    return FieldMask(a).unite(b);
}
//! Union of two optional fields.
constexpr FieldMask operator|(Field a, Field b) {
    return FieldMask(a).unite(b);
}

//! Fields every particle carries.
constexpr FieldMask kCoreFields = FieldBit::Position | FieldBit::Velocity | FieldBit::Mass |
                                  FieldBit::SmoothingLength | FieldBit::Id;
//! Every field.
constexpr FieldMask kAllFields = FieldMask::all();

} // namespace billow
