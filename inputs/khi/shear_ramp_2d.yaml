# SWIFT's linear-ramp Kelvin-Helmholtz growth-rate set-up (KelvinHelmholtzGrowthRate_2D):
# rho = 1, P = 2.5, gamma = 5/3, v_x = +0.5 in 0.25 < y < 0.75 and -0.5 outside with linear
# ramps of half-width d = 0.0317, seeded by v_y = 5e-4 sin(4 pi x) (Gaussians of variance
# 16 d^2 at both interfaces). In the linear phase E_y grows as exp(2 sigma t) with Rayleigh's
# sigma = 3.173 for this profile (src/analysis/LinearTheory.hpp; tests/physics/KhiGrowth.cpp).
scene:
  dimension: 2
  box: [1.0, 1.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: shear_ramp
    spacing: 0.0078125           # 128^2 particles
    density: 1.0
    pressure: 2.5
    inner_velocity: 0.5
    outer_velocity: -0.5
    ramp_half_width: 0.0317
    amplitude: 5.0e-4
    wavelength: 0.5
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 54                 # 2D: the support radius of 295 in 3D, in spacings
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: time_dependent
time:
  end: 1.0
  step_mode: block
output:
  directory: out/shear_ramp_2d
  snapshot_every: 0.05
analysis:
  khi: true
  mode_sum: mcnally              # both interfaces are seeded in phase
  growth_from: 0.4              # after the seed has relaxed into the eigenmode
  growth_to: 1.0
