//! \brief Particles between the device and the host layout of snapshots, initial conditions and
//! restart files (ParticleData: Gadget's layout, vectors with 3 columns).
#pragma once

#include "comm/Communicator.hpp"
#include "core/Box.hpp"
#include "core/ParticleData.hpp"
#include "core/ParticleSet.hpp"

#include <string>

namespace billow::io {

//! The locals of `particles` on the host in the snapshot layout, with every allocated
//! optional field (orderById makes a file's blocks of them). Positions are wrapped into a
//! periodic `box` unless `unwrapped` (a checkpoint keeps them where the list's pairs expect
//! them). Files hold the support radius 2h.
template <int Dim>
ParticleData toHost(const ParticleSet<Dim>& particles, const Box<Dim>& box, double time,
                    bool unwrapped = false);
//! Adds the neighbour list's state to a checkpoint's `p`: ListPositions and
//! ListSmoothingLength, the positions and h of its locals at the list's build.
template <int Dim>
void addListState(ParticleData& p, const VectorView<Dim>& positions, const ScalarView<>& h);

//! A ParticleSet of `data` (allocating `fields`, those of `ghost_fields` with ghost rows),
//! with h = default_h where the data has no SmoothingLength.
template <int Dim>
ParticleSet<Dim> particlesFromHost(const ParticleData& data, FieldMask fields,
                                   FieldMask ghost_fields, double default_h);

//! Sets every field of the locals from `share`, this rank's rows of a checkpoint (sorted by
//! ID, ascending across ranks), each local finding its row by ID; x and h from the list's
//! saved ListPositions and ListSmoothingLength, so that the list the run held can be built
//! again. Throws InputError naming `source` if a field the particles allocate is missing.
template <int Dim>
void setFromCheckpoint(ParticleSet<Dim>& particles, const ParticleData& share,
                       const std::string& source);
//! Sets x and h of the locals to the checkpoint's current values, fetched by ID from the
//! ranks that read them (after migration moved the locals to their owners). Collective.
template <int Dim>
void setCurrentPositions(ParticleSet<Dim>& particles, const ParticleData& share,
                         const Communicator& comm);

} // namespace billow::io
