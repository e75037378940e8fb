# Toro's test 3 (Toro 2009, table 4.1): p_L / p_R = 1e5 drives a strong shock (exact p* =
# 460.894, u* = 19.5975 for gamma = 1.4), a stress test of positivity and of the limiter.
scene:
  dimension: 1
  box: [2.0]
  periodic: true
  gamma: 1.4
  initial_conditions:
    generator: shock_tube
    spacing: 0.0025
    interface: 1.0
    left: {density: 1.0, pressure: 1000.0, velocity: 0.0}
    right: {density: 1.0, pressure: 0.01, velocity: 0.0}
hydro:
  scheme: mfm
  kernel: cubic_spline
  neighbours: 4
time:
  end: 0.012
  courant: 0.15
  step_mode: global
output:
  directory: out/mfm_toro_test3
