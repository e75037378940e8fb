//! \brief Built-in initial-condition generators, selected by scene.initial_conditions.generator.
#pragma once

#include "core/ParticleData.hpp"
#include "core/Units.hpp"
#include "io/Deck.hpp"
#include "scenes/SceneOptions.hpp"

#include <string>
#include <vector>

namespace billow::scenes {

//! The names of the generators, in the order messages list them.
const std::vector<std::string>& generatorNames();

//! Runs the generator named in `scene`, reading its keys from scene.initial_conditions;
//! temperatures convert to energies with `units`.
ParticleData generate(io::Deck& deck, const SceneOptions& scene, const Units& units);

//! Uniform cubic lattice (particles at cell centres), equal masses, uniform u and velocity.
//! Keys: spacing (required), density, pressure or internal_energy, velocity, jitter (random
//! displacement per component in [-jitter, jitter) spacings, < 0.5), seed (of the splitmix64
//! stream behind jitter).
ParticleData generateLattice(io::SectionReader& r, const SceneOptions& scene);

//! Riemann problem along x (Sod by default), 1D-3D: left state on [0, interface), right state on
//! [interface, L_x), equal masses (right spacing = spacing (rho_L / rho_R)^(1/d), rounded to whole
//! cells to 1% in density). Keys: spacing (of the left lattice, required), interface (L_x / 2),
//! left {density 1, pressure 1, velocity 0}, right {density 0.125, pressure 0.1, velocity 0}.
ParticleData generateShockTube(io::SectionReader& r, const SceneOptions& scene);

//! Sedov-Taylor blast: uniform lattice plus energy E shared equally (per unit mass) by the
//! particles within injection_radius of the box centre. Keys: spacing (required), density (1),
//! pressure (background, 1e-6), energy (1), injection_radius (2 spacing).
ParticleData generateSedov(io::SectionReader& r, const SceneOptions& scene);

//! Gresho-Chan vortex, 2D only, centred in the box (profiles in scenes/Gresho.hpp). Keys:
//! spacing (required), density (1), background_pressure (P0, 5).
ParticleData generateGresho(io::SectionReader& r, const SceneOptions& scene);

//! Two-layer Kelvin-Helmholtz (Beck et al. 2015, thesis eq. 2.3-2.4; Read et al. 2010 with
//! other keys), 2D or 3D: a dense layer |y - L_y/2| < interface between light ones, equal-mass
//! lattices, pressure equilibrium. Keys: spacing (light lattice, L_y / 256), resolution (1,
//! divides the spacing), interface (L_y / 4), dense {density 6.26e-8, temperature 2.5e6 |
//! pressure, velocity -40}, light {3.13e-8, 5e6, 40}, perturbation {amplitude 4 (0:
//! unperturbed), wavelength 128, width 0.2 wavelength}. Prints the Mach numbers and tau_KH.
ParticleData generateKelvinHelmholtz(io::SectionReader& r, const SceneOptions& scene,
                                     const Units& units);

//! SWIFT's linear-ramp KHI growth-rate set-up on a uniform lattice: v_x = inner_velocity (0.5)
//! in L_y/4 < y < 3L_y/4, outer_velocity (-0.5) outside, linear ramps of ramp_half_width
//! (0.0317 L_y), v_y = amplitude (5e-4) sin(2 pi x / wavelength (L_x/2)) times Gaussians of
//! variance 16 d^2 at both interfaces. Keys also: spacing (required), density (1), pressure
//! (2.5).
ParticleData generateShearRamp(io::SectionReader& r, const SceneOptions& scene);

//! McNally et al. (2012) smooth KHI on a uniform lattice with masses rho(y) V (eq. 1-4 of the
//! paper): outer_density 1, inner_density 2, outer_velocity 0.5, inner_velocity -0.5,
//! smoothing 0.025 L_y, pressure 2.5, v_y = amplitude (0.01) sin(2 pi x / wavelength (L_x/2)).
ParticleData generateMcNally(io::SectionReader& r, const SceneOptions& scene);

//! Decaying shear wave v_x = amplitude (0.01) sin(2 pi mode y / L_y) on a uniform lattice of
//! density (1) and pressure (1): spacing (required), mode (1).
ParticleData generateShearWave(io::SectionReader& r, const SceneOptions& scene);

} // namespace billow::scenes
