"""\\brief The intrinsic (numerical) viscosity of each scheme in 3D, measured as the thesis does
in section 3.6: the Beck et al. (2015) set-up without perturbation (inputs/khi/beck_2015_3d.yaml
at the thesis' spacing, in a slab 8 kpc wide in x, since the unperturbed flow depends on y
alone, and 128 kpc high with layers 64 kpc thick, since the interfaces diffuse over less than
10 kpc by t = 4), the erf fit of eq. 3.5 to the mean v_x of 127 bins of the upper half at
t = 1, 2, 3, 4, averaged. Configurations: the thesis' SPH of chapter 3 (Wendland C6, constant
conductivity, Cullen-Dehnen switch, wake-up) at 150 and 295 neighbours and MFM with the cubic
spline at 32 (28 minutes on 2 cores). MFM with Wendland C6 at 295 costs about an hour more
here and is left to a larger machine (add it to CONFIGS).

Usage: khi_intrinsic_viscosity.py BUILD_BIN_DIR INPUTS_DIR RUNS_DIR DOCS_DIR [--reuse]; writes
DOCS_DIR/validation/khi_intrinsic_viscosity.md (a table that docs/validation/khi.md includes)."""
import os
import sys

import numpy as np

from report_runs import run_deck

args = [a for a in sys.argv[1:] if a != "--reuse"]
reuse = "--reuse" in sys.argv
bin_dir, inputs, runs_dir, docs_dir = args[:4]

SPH = ["viscosity.mode=cullen_dehnen", "conductivity.mode=constant", "time.wake_up=true"]
CONFIGS = [
    ("SPH WC6 150, constant AC", ["hydro.neighbours=150"] + SPH),
    ("SPH WC6 295, constant AC", ["hydro.neighbours=295"] + SPH),
    ("MFM cubic 32", ["hydro.scheme=mfm", "hydro.kernel=cubic_spline", "hydro.neighbours=32"]),
]


def run(name, sets):
    out = f"{runs_dir}/{name.replace(' ', '_').replace(',', '')}"
    slab = ["scene.box=[8.0, 128.0, 8.0]", "scene.initial_conditions.interface=32.0",
            "analysis.interface=32.0", "scene.initial_conditions.perturbation.amplitude=0.0",
            "time.end=4.0", "output.snapshot_every=1.0"]
    seconds = run_deck(bin_dir, f"{inputs}/khi/beck_2015_3d.yaml", out, slab + sets,
                       "intrinsic_wall_seconds", reuse)
    return out, seconds


rows = ["| configuration | nu at t = 1, 2, 3, 4 | mean nu | wall s |", "|---|---|---|---|"]
for name, sets in CONFIGS:
    out, seconds = run(name, sets)
    fits = np.genfromtxt(f"{out}/khi_viscosity.csv", delimiter=",", names=True)
    nu = fits["nu_fit"][fits["time"] > 0]
    rows.append(f"| {name} | {', '.join(f'{v:.2f}' for v in nu)} | {np.mean(nu):.2f} | "
                f"{seconds:.0f} |")
    print(rows[-1], flush=True)

target = f"{docs_dir}/validation/khi_intrinsic_viscosity.md"
with open(target + ".tmp", "w") as f:
    f.write("\n".join(rows) + "\n")
os.replace(target + ".tmp", target)
