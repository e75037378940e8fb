# Sod's shock tube in 1D (gamma = 1.4; Toro's test 1): left (rho, v, P) = (1, 0, 1), right
# (0.125, 0, 0.1), interface at x = 1 in a periodic box [0, 2) (the second interface at x = 0
# is 1 away: its waves do not reach |x - 1| < 0.5 by t = 0.2). Exact star state at t = 0.2:
# p* = 0.30313, u* = 0.92745 (tests/physics/SodShockTube.cpp compares against it).
scene:
  dimension: 1
  box: [2.0]                     # the tube [0, 2)
  periodic: true
  gamma: 1.4
  initial_conditions:
    generator: shock_tube
    spacing: 0.0025              # left-state lattice spacing (400 per unit length)
    interface: 1.0               # x of the discontinuity
    left: {density: 1.0, pressure: 1.0, velocity: 0.0}
    right: {density: 0.125, pressure: 0.1, velocity: 0.0}
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 8                  # in 1D: N = 2 (2h) / dx, so h = 2 dx
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: constant
  alpha: 1.0
time:
  end: 0.2
  courant: 0.15
output:
  directory: out/sod_1d
