//! \brief Built-in initial-condition generators, selected by scene.initial_conditions.generator.
#pragma once

#include "io/Deck.hpp"
#include "io/Params.hpp"
#include "io/ParticleData.hpp"

namespace billow::scenes {

//! Runs the generator named in `scene`, reading its keys from scene.initial_conditions.
io::ParticleData generate(io::Deck& deck, const io::SceneParams& scene);

//! Uniform cubic lattice (particles at cell centres), equal masses, uniform u and velocity.
//! Keys: spacing (required), density, pressure or internal_energy, velocity, jitter (random
//! displacement per component in [-jitter, jitter) spacings, < 0.5), seed (of the splitmix64
//! stream behind jitter).
io::ParticleData generateLattice(io::SectionReader& r, const io::SceneParams& scene);

//! Riemann problem along x (Sod by default), 1D-3D: left state on [0, interface), right state on
//! [interface, L_x), equal masses (right spacing = spacing (rho_L / rho_R)^(1/d), rounded to whole
//! cells to 1% in density). Keys: spacing (of the left lattice, required), interface (L_x / 2),
//! left {density 1, pressure 1, velocity 0}, right {density 0.125, pressure 0.1, velocity 0}.
io::ParticleData generateShockTube(io::SectionReader& r, const io::SceneParams& scene);

//! Sedov-Taylor blast: uniform lattice plus energy E shared equally (per unit mass) by the
//! particles within injection_radius of the box centre. Keys: spacing (required), density (1),
//! pressure (background, 1e-6), energy (1), injection_radius (2 spacing).
io::ParticleData generateSedov(io::SectionReader& r, const io::SceneParams& scene);

//! Gresho-Chan vortex, 2D only, centred in the box (profiles in scenes/Gresho.hpp). Keys:
//! spacing (required), density (1), background_pressure (P0, 5).
io::ParticleData generateGresho(io::SectionReader& r, const io::SceneParams& scene);

} // namespace billow::scenes
