# Decaying shear wave in the thesis' units (table 2.1; validation of chapter 4's viscosity):
# v_x = A sin(2 pi y / L_y) in a uniform periodic gas of the thesis' mean density with a
# Braginskii shear viscosity at a fixed 3e7 K. The exact solution keeps its shape and decays
# as exp(-nu k^2 t), nu = eta / rho, k = 2 pi / L_y; shear_fraction 1e-3 gives nu = 29.38
# (thesis table 4.1). tests/physics/ViscousFlows.cpp runs it for nu = 7.345, 29.38, 58.76.
scene:
  dimension: 2
  box: [64.0, 64.0]              # kpc
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: shear_wave
    spacing: 1.3333333333333333  # 48^2 particles
    density: 4.695e-8            # (rho_1 + rho_2) / 2 of the Beck et al. (2015) set-up
    pressure: 3.1776e-5          # 1e5 K at mu = 1.2195: c = 33.6 km/s, so v_x / c = 0.03
    amplitude: 1.0               # km/s
    mode: 1
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 60                 # in 2D: N = pi (2h)^2 / dx^2
viscosity:
  mode: constant
  alpha: 0.0                     # no artificial viscosity: the decay is the physical one
conductivity:
  mode: off
physical_viscosity:
  mode: braginskii
  shear_fraction: 1.0e-3         # nu = 29.38 at the mean density (thesis table 4.1)
  temperature: 3.0e7             # K, as in the thesis' chapter 4
time:
  end: 1.0                       # nu k^2 t = 0.283
  step_mode: global
output:
  directory: out/shear_wave_2d
