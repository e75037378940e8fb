# Toro's 123 problem (Toro 2009, table 4.1, test 2): two rarefactions receding at u = -+2
# leave a near-vacuum star region (exact p* = 0.00189 for gamma = 1.4, u* = 0). At t = 0.15
# the star region holds less mass than one particle at this resolution; the test checks
# positivity and the pressure at the centre (docs/schemes/mfm.md).
scene:
  dimension: 1
  box: [2.0]
  periodic: true                 # the colliding flows at x = 0 stay outside |x - 1| < 0.5
  gamma: 1.4
  initial_conditions:
    generator: shock_tube
    spacing: 0.0025
    interface: 1.0
    left: {density: 1.0, pressure: 0.4, velocity: -2.0}
    right: {density: 1.0, pressure: 0.4, velocity: 2.0}
hydro:
  scheme: mfm
  kernel: cubic_spline
  neighbours: 4
time:
  end: 0.15
  courant: 0.15
  step_mode: global
output:
  directory: out/mfm_toro_123
