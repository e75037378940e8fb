//! \brief Names of the optional per-particle fields and the mask a scheme uses to ask for them.
#pragma once

#include <cstdint>

namespace billow {

//! Optional scalar fields; positions, velocities, masses, h and IDs are always present.
enum class ScalarField : int {
    InternalEnergy, //!< specific internal energy u
    Density,        //!< mass density rho
    Pressure,       //!< thermal pressure P
    Count           //!< number of scalar fields (not a field)
};

//! Fields the halo may copy to ghosts and a scene may allocate, as bits.
enum class FieldBit : std::uint32_t {
    Position = 1u << 0,
    Velocity = 1u << 1,
    Mass = 1u << 2,
    SmoothingLength = 1u << 3,
    Id = 1u << 4,
    InternalEnergy = 1u << 5,
    Density = 1u << 6,
    Pressure = 1u << 7,
};

//! A set of fields.
class FieldMask {
public:
    constexpr FieldMask() = default;
    //! A mask with one field.
    constexpr FieldMask(FieldBit b) : _bits(static_cast<std::uint32_t>(b)) {}
    //! Union.
    constexpr FieldMask operator|(FieldMask o) const { return FieldMask(_bits | o._bits); }
    //! Whether every field of `o` is in this mask.
    constexpr bool has(FieldMask o) const { return (_bits & o._bits) == o._bits; }
    //! Raw bits (for logging).
    constexpr std::uint32_t bits() const { return _bits; }

private:
    constexpr explicit FieldMask(std::uint32_t bits) : _bits(bits) {}
    std::uint32_t _bits = 0;
};

//! Union of two field bits.
constexpr FieldMask operator|(FieldBit a, FieldBit b) {
    return FieldMask(a) | FieldMask(b);
}

//! The bit of an optional scalar field.
constexpr FieldBit bitOf(ScalarField f) {
    switch (f) {
    case ScalarField::InternalEnergy:
        return FieldBit::InternalEnergy;
    case ScalarField::Density:
        return FieldBit::Density;
    default:
        return FieldBit::Pressure;
    }
}

//! Fields every particle carries.
constexpr FieldMask kCoreFields = FieldBit::Position | FieldBit::Velocity | FieldBit::Mass |
                                  FieldBit::SmoothingLength | FieldBit::Id;

} // namespace billow
