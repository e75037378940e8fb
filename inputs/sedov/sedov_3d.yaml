# Sedov-Taylor point explosion in 3D (gamma = 5/3): E = 1 deposited at the centre of a uniform,
# cold (P = 1e-6) gas of density 1. The shock radius follows R_s = 1.15167 (E t^2 / rho)^(1/5),
# 0.3475 at t = 0.05 (tests/physics/SedovBlast.cpp compares against src/analysis/SedovSolution).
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
    # injection_radius defaults to two spacings: the 33 particles nearest the centre
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 100
conductivity:
  mode: off                      # a blast in uniform gas has no contact to smooth (see docs)
time:
  end: 0.05
  courant: 0.15
output:
  directory: out/sedov_3d
