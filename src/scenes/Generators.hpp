//! \brief Built-in initial-condition generators, selected by scene.initial_conditions.generator.
#pragma once

#include "io/Deck.hpp"
#include "io/Params.hpp"
#include "io/ParticleData.hpp"

namespace billow::scenes {

//! Runs the generator named in `scene`, reading its keys from scene.initial_conditions.
io::ParticleData generate(io::Deck& deck, const io::SceneParams& scene);

//! Uniform cubic lattice (particles at cell centres), equal masses, uniform u and velocity.
//! Keys: spacing (required), density, pressure or internal_energy, velocity.
io::ParticleData generateLattice(io::SectionReader& r, const io::SceneParams& scene);

} // namespace billow::scenes
