# The Gresho-Chan vortex in 2D with meshless finite mass: a stationary pressure-supported
# vortex, so L1(v_phi) at t = 1 is pure numerical error (inputs/gresho/gresho_2d.yaml with
# hydro.scheme = mfm; tests/physics/GreshoVortex.cpp compares both schemes' convergence).
scene:
  dimension: 2
  box: [1.0, 1.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: gresho
    spacing: 0.03125             # 32^2 particles
    density: 1.0
    background_pressure: 5.0
hydro:
  scheme: mfm
  kernel: wendland_c6
  neighbours: 60                 # in 2D: N = pi (2h)^2 / dx^2
time:
  end: 1.0
  courant: 0.15
output:
  directory: out/mfm_gresho_2d
