# The scene SWIFT 2026.04 was timed on for the performance comparison (issue 7; SWIFT's
# examples/HydroTests/KelvinHelmholtzGrowthRate_3D): a 64^3 cubic lattice (262,144 particles,
# spacing 1/64, cell centres) in a periodic unit cube, rho = 1, P = 2.5, gamma = 5/3, v_x = -0.5
# / +0.5 with linear ramps of half-width 0.0317 around y = 0.25 and 0.75, seed
# v_y = 5e-4 sin(4 pi x) [exp(-(y-0.25)^2/(32 d^2)) + exp(-(y-0.75)^2/(32 d^2))], CFL 0.1, no
# output. Neighbour numbers count particles inside the support radius (docs/kernels.md), the
# quantity matched against SWIFT's runs: 122 and 304 (SPHENIX, Wendland C6), 56 (GIZMO-MFM,
# cubic spline). perf/swift runs it for a fixed number of steps at each of them.
scene:
  dimension: 3
  box: [1.0, 1.0, 1.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: shear_ramp
    spacing: 0.015625            # 64^3 particles at cell centres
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
  neighbours: 304
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: time_dependent
time:
  end: 2.0
  courant: 0.1
  step_mode: block
output:
  directory: out/swift_khi_3d
