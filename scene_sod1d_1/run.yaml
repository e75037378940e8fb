scene:
  dimension: 1
  box: [2]
  periodic: true
  gamma: 1.4
  initial_conditions:
    generator: shock_tube
    spacing: 0.00125
    interface: 1
    left:
      density: 1
      pressure: 1
      velocity: 0
    right:
      density: 0.125
      pressure: 0.1
      velocity: 0
hydro:
  scheme: sph
  kernel: wendland_c6
  neighbours: 8
  search_skin: 0.1
  formulation: entropy
  h_tolerance: 0.0001
  h_max_iterations: 50
viscosity:
  mode: cullen_dehnen
  alpha: 1
  alpha_min: 0.025
  alpha_max: 1
  beta: 3
  decay_length: 4
  balsara: true
conductivity:
  mode: constant
  alpha: 1
  alpha_min: 0
  alpha_max: 1
mfm:
  limiter: springel
  riemann: hllc
  beta_min: 1
  beta_max: 2
  condition_critical: 100
  condition_danger: 1000
units:
  mass_in_g: 1.989e+43
  length_in_cm: 3.086e+21
  velocity_in_cm_per_s: 100000
  mean_molecular_weight: 1.2195121951219512
physical_viscosity:
  mode: off
analysis:
  khi: false
  wavelength: 0
  interface: 0
  mode_sum: thesis
  height_bins: 100
  width_density_bins: 20
  width_bins: 115
  erf_bins: 127
  purity: 0.95
  mixed_threshold: 0.1
  erf_until: 4
  growth_from: 0
  growth_to: 0
time:
  begin: 0
  end: 0.2
  courant: 0.15
  max_steps: 0
  step_mode: global
  max_dt: 0
  acceleration_eta: 0.025
  wake_up: true
  wake_up_factor: 3
  neighbour_step_ratio: 4
output:
  directory: /work/main/scene_sod1d_1
  snapshot_every: 0
  diagnostics_every: 1
  progress: never
