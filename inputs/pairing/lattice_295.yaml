# The pairing instability (Schuessler & Schmitt 1981; Dehnen & Aly 2012; thesis section 2.3.3 and
# appendix B): a gently perturbed 3D lattice at rest, smoothed over ~295 neighbours. The cubic
# spline's Fourier transform has negative parts, so at this neighbour number its particles
# collapse into pairs; the Wendland C6 kernel's does not, so its lattice stays regular.
scene:
  dimension: 3
  box: [1.0, 1.0, 1.0]
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions:
    generator: lattice
    spacing: 0.0625              # 16^3 particles
    density: 1.0
    pressure: 0.6                # sound speed 1
    jitter: 0.05                 # displacements up to 5% of the spacing seed the instability
hydro:
  scheme: sph
  kernel: cubic_spline
  neighbours: 295
time:
  end: 2.0
  courant: 0.15
output:
  directory: out/pairing
