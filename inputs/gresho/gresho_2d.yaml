# The Gresho-Chan vortex in 2D (SWIFT's setup): a rotating, pressure-supported vortex in
# equilibrium, v_phi = 5 r (r < 0.2), 2 - 5 r (0.2 <= r < 0.4), 0 beyond, rho = 1,
# gamma = 5/3. The exact solution is stationary, so any change of v_phi is numerical error
# (tests/physics/GreshoVortex.cpp measures L1(v_phi) at t = 1).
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
  scheme: sph
  kernel: wendland_c6
  neighbours: 60                 # in 2D: N = pi (2h)^2 / dx^2
time:
  end: 1.0
  courant: 0.15
output:
  directory: out/gresho_2d
