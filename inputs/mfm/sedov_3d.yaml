# The Sedov-Taylor blast in 3D with meshless finite mass (the thesis' MFM kernel: cubic spline,
# 32 neighbours): 32^3 particles, E = 1 in the 33 particles nearest the centre, shock radius
# R_s = 0.3475 at t = 0.05 (tests/physics/SedovBlast.cpp fits it).
scene:
  dimension: 3
  box: [1.0, 1.0, 1.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: sedov
    spacing: 0.03125             # 32^3 particles
    density: 1.0
    pressure: 1.0e-6
    energy: 1.0
hydro:
  scheme: mfm
  kernel: cubic_spline
  neighbours: 32
time:
  end: 0.05
  courant: 0.15
  step_mode: global              # global or block: both conserve energy to round-off
output:
  directory: out/mfm_sedov_3d
