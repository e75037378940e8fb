# The thesis' Kelvin-Helmholtz set-up (Beck et al. 2015; thesis section 2.2, eq. 2.3-2.5) in
# a 2D slice of the thesis' box (256 x 256, ~98k particles at resolution 1) in the thesis'
# final SPH configuration: Wendland C6 at 54 neighbours (the 2D count inside the support
# radius of 295 in 3D, in lattice spacings: N_2D = pi (3 N_3D / 4 pi)^(2/3)), Cullen-Dehnen
# switch with Balsara limiter, time-dependent
# conductivity, block steps with the wake-up limiter. Internal units of table 2.1 (1e10 Msun,
# kpc, km/s). resolution 0.25 (~6k particles) runs on a laptop in minutes.
scene:
  dimension: 2
  box: [256.0, 256.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: kelvin_helmholtz
    spacing: 1.0                 # light layer; the dense one is 2^(-1/3) finer (equal masses)
    resolution: 1.0
    interface: 64.0              # dense layer |y - 128| < 64
    dense: {density: 6.26e-8, temperature: 2.5e6, velocity: -40.0}
    light: {density: 3.13e-8, temperature: 5.0e6, velocity: 40.0}
    perturbation: {amplitude: 4.0, wavelength: 128.0, width: 25.6}   # eq. 2.4
units:
  mean_molecular_weight: 1.2195  # gives the thesis' Mach numbers 0.23 and 0.17
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 54                 # 2D: the support radius of 295 in 3D, in spacings
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: time_dependent
time:
  end: 8.0
  step_mode: block
  wake_up: true
output:
  directory: out/khi_beck_2d
  snapshot_every: 0.25
analysis:
  khi: true                      # the thesis' diagnostics at every snapshot (khi_*.csv)
  wavelength: 128.0
  interface: 64.0
  erf_until: 4.0
  growth_from: 0.15              # after the initial drop of v_y (thesis section 3.2)
  growth_to: 3.39                # tau_KH
