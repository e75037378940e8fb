# The default deck of `scripts/run` and of `billow run` without a deck: SPH gas on a periodic
# lattice in uniform motion, each particle displaced by up to 10% of the spacing, so that
# pressure forces, the viscosity switch and block time steps all have work to do while the
# lattice relaxes. (Becomes the small Kelvin-Helmholtz deck with the KHI study.)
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
    jitter: 0.1                  # random displacement, in spacings, per coordinate
hydro:
  scheme: sph                    # smoothed particle hydrodynamics (docs/schemes/sph.md)
  kernel: wendland_c6            # cubic_spline | quintic_spline | wendland_c2 | wendland_c4 | wendland_c6
  neighbours: 100                # target neighbour number inside the support radius 2h
time:
  end: 4.0                       # end time
  courant: 0.15                  # dt = courant 2h / v_sig (thesis eq. 2.20)
output:
  directory: out/default         # snapshots, diagnostics.csv and run.yaml go here
  snapshot_every: 2.0            # time between snapshots
