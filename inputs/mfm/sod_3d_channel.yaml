# SWIFT's 3D Sod tube (gamma = 5/3) with meshless finite mass at 200 left-state particles per
# unit length. The lattice tube is planar, so a narrow periodic channel (0.05 x 0.05, ten
# left-state particles across, five times the kernel support) holds the same solution as a
# wide one at a fifth of the cost per unit length. Below ~150 particles per unit length the
# compressed right state between contact and shock is a handful of ringing planes and no scheme
# meets a 1% plateau (docs/schemes/mfm.md). Exact: p* = 0.293945, u* = 0.841195 at t = 0.2.
scene:
  dimension: 3
  box: [2.0, 0.05, 0.05]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: shock_tube
    spacing: 0.005               # left-state lattice spacing; the right state's is 0.01
    interface: 1.0
    left: {density: 1.0, pressure: 1.0, velocity: 0.0}
    right: {density: 0.125, pressure: 0.1, velocity: 0.0}
hydro:
  scheme: mfm
  kernel: cubic_spline           # the thesis' MFM kernel and neighbour number
  neighbours: 32
time:
  end: 0.2
  courant: 0.15
  step_mode: global
output:
  directory: out/mfm_sod_3d_channel
