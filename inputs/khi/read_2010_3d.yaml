# The Read et al. (2010) Kelvin-Helmholtz set-up as the thesis ran it (chapter 5, table 5.1):
# box 1 x 1 x 1/32, the Beck et al. (2015) densities and temperatures, v_x = -+26 km/s (Mach
# 0.15 and 0.11), lambda = 0.5, delta v_y = |v_x| / 8 = 3.25, sigma = 0.2 lambda; tau_KH =
# 0.0204. The thesis' two variants: delta v_y = 2.6 (section 5.2.1:
# --set scene.initial_conditions.perturbation.amplitude=2.6) and v_x = -+40 (5.2.2: set both
# layers' velocity). spacing 1/256 is the lattice of beck_2015_3d.yaml scaled by 1/256 (785k
# particles, 8 light cells across z); lower `resolution` for a laptop (0.5 is the coarsest at
# which 295 neighbours still fit the box's thickness).
scene:
  dimension: 3
  box: [1.0, 1.0, 0.03125]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: kelvin_helmholtz
    spacing: 0.00390625
    resolution: 1.0
    interface: 0.25
    dense: {density: 6.26e-8, temperature: 2.5e6, velocity: -26.0}
    light: {density: 3.13e-8, temperature: 5.0e6, velocity: 26.0}
    perturbation: {amplitude: 3.25, wavelength: 0.5, width: 0.1}
units:
  mean_molecular_weight: 1.2195
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 295
viscosity:
  mode: cullen_dehnen
conductivity:
  mode: time_dependent
time:
  end: 0.1632                    # 8 tau_KH
output:
  directory: out/khi_read_3d
  snapshot_every: 0.0051         # tau_KH / 4
analysis:
  khi: true
  wavelength: 0.5
  interface: 0.25
  erf_until: 0.0816
  growth_from: 0.003
  growth_to: 0.0204
