# SWIFT's periodic 3D Sod tube (gamma = 5/3): left (rho, v, P) = (1, 0, 1), right
# (0.125, 0, 0.1) in the box [-1, 1] x [0, 0.5]^2, here shifted to [0, 2) x [0, 0.5)^2 with the
# interface at x = 1. Exact star state: p* = 0.293945, u* = 0.841195.
scene:
  dimension: 3
  box: [2.0, 0.5, 0.5]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: shock_tube
    spacing: 0.03125             # left-state lattice spacing (32 per unit length)
    interface: 1.0
    left: {density: 1.0, pressure: 1.0, velocity: 0.0}
    right: {density: 0.125, pressure: 0.1, velocity: 0.0}
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 295                # the thesis' value; with 64-100 the 2:1 lattice contact is under-resolved
time:
  end: 0.2
  courant: 0.15
output:
  directory: out/sod_3d
