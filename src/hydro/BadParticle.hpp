//! \brief The check every step ends with: the first particle whose state is NaN, infinite or out
//! of range, so that the run can stop with its ID and write a failure snapshot.
#pragma once

#include "core/ParticleSet.hpp"

#include <utility>

namespace billow {

//! Index of the first particle in `rows` with a non-finite or non-positive density, h or
//! thermal variable `thermal`, or a non-finite rate, acceleration, velocity or position, and
//! the field's name; -1 if none.
template <int Dim>
std::pair<Index, const char*> firstBadParticle(const ParticleSet<Dim>& p, const IndexView<>& rows,
                                               Field thermal);

} // namespace billow
