# The default deck of `scripts/run` and of `billow run` without a deck: gas on a uniform
# periodic lattice, moving uniformly, with the density evaluated every step. Free streaming
# keeps the lattice intact, so every SPH density must stay at its initial lattice value.
# (Becomes the small Kelvin-Helmholtz deck once the SPH scheme lands.)
scene:
  dimension: 3                   # 1, 2 or 3
  box: [32.0, 32.0, 32.0]        # box lengths, one per dimension; the box spans [0, L)
  periodic: true                 # periodic in every dimension
  gamma: 1.6666667               # adiabatic index
  initial_conditions:
    generator: lattice           # built-in generator (or `file: ics.hdf5`)
    spacing: 1.0                 # lattice spacing; must divide every box length
    density: 1.0                 # mass density
    pressure: 1.0                # thermal pressure (or internal_energy)
    velocity: [0.5, 0.25, 0.0]   # uniform velocity
hydro:
  scheme: density                # density pass only (free streaming)
  kernel: wendland_c6            # cubic_spline | quintic_spline | wendland_c2 | wendland_c4 | wendland_c6
  neighbours: 100                # target neighbour number inside the support radius 2h
time:
  end: 4.0                       # end time
  courant: 0.5                   # dt = courant * min h / max |v| for free streaming
output:
  directory: out/default         # snapshots, diagnostics.csv and run.yaml go here
  snapshot_every: 2.0            # time between snapshots
