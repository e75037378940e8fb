"""CPU against GPU: two run directories of the same deck agree within a round-off tolerance.

Usage: compare.py REFERENCE RUN [TOLERANCE]

Every column of diagnostics.csv, and every dataset of /PartType0 in each snapshot the reference
holds, must agree to TOLERANCE (default 1e-10) of its own scale: the largest magnitude of that
column or dataset in the reference (momentum against sqrt(2 M E_kin), since it is zero up to
round-off). Particle IDs must be equal. Why 1e-10: the two builds differ in fused multiply-adds
and in the order of the few reductions that are not blocked the same way, about 1e-16 per
operation; over the decks' ~20 global steps that grows by far less than six orders of
magnitude, while any real difference (a missing term, a wrong neighbour) shows at 1e-6 or
above. Prints the worst relative difference of each; exits 1 on a disagreement.
"""

import csv
import pathlib
import sys

import h5py
import numpy as np


def diagnostics(path):
    rows = list(csv.reader(open(path)))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def main():
    reference, run = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-10
    failures = []
    worst_overall = 0.0

    names, a = diagnostics(reference / "diagnostics.csv")
    names_b, b = diagnostics(run / "diagnostics.csv")
    if names != names_b or a.shape != b.shape:
        failures.append(f"diagnostics.csv: {a.shape} against {b.shape} rows and columns")
    else:
        col = dict(zip(names, a.T))
        momentum_scale = np.sqrt(2 * col["mass"].max() * col["kinetic"].max())
        for c, name in enumerate(names):
            scale = momentum_scale if name.startswith("momentum") else np.abs(a[:, c]).max()
            worst = np.abs(a[:, c] - b[:, c]).max() / max(scale, 1e-300)
            worst_overall = max(worst_overall, worst)
            if worst > tolerance:
                failures.append(f"diagnostics {name}: {worst:.2e} of its scale")

    snapshots = sorted(reference.glob("snapshot_[0-9]*.hdf5"))
    if not snapshots:
        failures.append(f"{reference}: no snapshots")
    for snap in snapshots:
        other = run / snap.name
        if not other.exists():
            failures.append(f"{other}: missing")
            continue
        with h5py.File(snap, "r") as fa, h5py.File(other, "r") as fb:
            ga, gb = fa["PartType0"], fb["PartType0"]
            for key in ga:
                x, y = ga[key][...], gb[key][...] if key in gb else None
                if y is None or x.shape != y.shape:
                    failures.append(f"{snap.name} {key}: missing or of another shape")
                    continue
                if key == "ParticleIDs":
                    if not np.array_equal(x, y):
                        failures.append(f"{snap.name} ParticleIDs differ")
                    continue
                scale = max(np.abs(x).max(), 1e-300)
                worst = np.abs(x.astype(float) - y.astype(float)).max() / scale
                worst_overall = max(worst_overall, worst)
                if worst > tolerance:
                    failures.append(f"{snap.name} {key}: {worst:.2e} of its scale")
    print(f"compare {reference.name}: worst relative difference {worst_overall:.2e} "
          f"(tolerance {tolerance:.0e}) over diagnostics and {len(snapshots)} snapshots")
    for f in failures:
        print(f"  FAIL {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
