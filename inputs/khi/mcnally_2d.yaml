# The well-posed Kelvin-Helmholtz test of McNally, Lyra & Passy (2012): smooth density (1 and 2)
# and velocity (+-0.5) transitions of width L = 0.025 at y = 0.25 and 0.75, P = 2.5, gamma
# 5/3, seeded by v_y = 0.01 sin(4 pi x). The mode amplitude uses McNally's sum over both
# interfaces (analysis.mode_sum: mcnally). Masses carry the density (uniform lattice).
scene:
  dimension: 2
  box: [1.0, 1.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: mcnally
    spacing: 0.0078125           # 128^2 particles
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 54                 # 2D: the support radius of 295 in 3D, in spacings
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: time_dependent
time:
  end: 2.0
output:
  directory: out/mcnally_2d
  snapshot_every: 0.1
analysis:
  khi: true
  mode_sum: mcnally
  growth_from: 0.2
  growth_to: 1.0
