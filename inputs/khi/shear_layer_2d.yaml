# The viscous shear layer (thesis sections 3.6 and 4.3 without the perturbation): two
# streams at -+40 km/s meeting at y' = +-64, here at one density (the thesis' mean, 4.695e-8)
# so that v_x(y) = 40 erf(y / (2 sqrt(nu t))) (eq. 3.5) is the exact solution with
# nu = eta / rho. A narrow box in x suffices: the flow depends on y alone. The erf fit of
# `analysis` gives the effective nu (khi_viscosity.csv, khi_summary.csv nu_mean);
# tests/physics/ViscousFlows.cpp checks it against the input nu of thesis table 4.1.
scene:
  dimension: 2
  box: [32.0, 256.0]             # kpc
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: kelvin_helmholtz
    spacing: 2.0
    interface: 64.0
    dense: {density: 4.695e-8, temperature: 3.0e6, velocity: -40.0}
    light: {density: 4.695e-8, temperature: 3.0e6, velocity: 40.0}
    perturbation: {amplitude: 0.0}
units:
  mean_molecular_weight: 1.2195
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 54                 # 2D: the support radius of 295 in 3D, in spacings
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: time_dependent
physical_viscosity:
  mode: braginskii
  shear_fraction: 1.0e-3         # nu = 29.38 (thesis table 4.1)
  temperature: 3.0e7             # K
time:
  end: 4.0
  step_mode: block
output:
  directory: out/shear_layer_2d
  snapshot_every: 1.0
analysis:
  khi: true
  interface: 64.0
  erf_until: 4.0
