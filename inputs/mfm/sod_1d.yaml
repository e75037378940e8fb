# Sod's shock tube in 1D with meshless finite mass (Toro's test 1, gamma = 1.4): the SPH deck
# inputs/sod/sod_1d.yaml with hydro.scheme = mfm. Exact star state at t = 0.2: p* = 0.30313,
# u* = 0.92745 (tests/physics/MfmShockTubes.cpp compares against it).
scene:
  dimension: 1
  box: [2.0]                     # the tube [0, 2), periodic: the second interface at x = 0
  periodic: true                 # is 1 away and its waves stay outside |x - 1| < 0.5
  gamma: 1.4
  initial_conditions:
    generator: shock_tube
    spacing: 0.0025              # left-state lattice spacing (400 per unit length)
    interface: 1.0
    left: {density: 1.0, pressure: 1.0, velocity: 0.0}
    right: {density: 0.125, pressure: 0.1, velocity: 0.0}
hydro:
  scheme: mfm
  kernel: cubic_spline
  neighbours: 4                  # in 1D N = 2 (2h) / dx: h = dx, two neighbours each side
mfm:
  limiter: springel              # springel | gizmo
  riemann: hllc                  # hllc | exact
time:
  end: 0.2
  courant: 0.15                  # dt = 2 C (m / rho) / v_sig
  step_mode: global              # momentum and energy conserved to round-off
output:
  directory: out/mfm_sod_1d
