"""\\brief The KHI reproduction report's figures and tables (docs/validation/khi.md): the thesis'
sequence of SPH configurations (section 2.3: standard, + conductivity, Wendland C6 295, + the
viscosity switch, + wake-up) and its MFM runs (cubic spline 32 and 50, Wendland C6 295 with both
limiters) on the 2D slice of the Beck et al. (2015) box (inputs/khi/beck_2015_2d.yaml) to t = 8:
density maps at t = 3, 4, 6, 7 (thesis figures 2.2-2.11 in kind) and the diagnostic curves
(figures 3.2-3.14 in kind), plus a table per configuration.

Neighbour numbers map to 2D at the same support radius in lattice spacings: N_2D =
pi (3 N_3D / (4 pi))^(2/3) (295 -> 54, 150 -> 34, 64 -> 19, 50 -> 16, 32 -> 12).

Usage: khi_report.py BUILD_BIN_DIR INPUTS_DIR RUNS_DIR DOCS_DIR [RESOLUTION] [--reuse];
RESOLUTION 0.5 (25k particles; 60 minutes on 2 cores) by default, 0.25 for a 10-minute
look. Runs go to RUNS_DIR (with --reuse a run that finished at the same resolution is not run
again); writes DOCS_DIR/img/khi_maps.png and khi_curves.png, and DOCS_DIR/validation/khi.md
from the generated table and the hand-written discussion in
DOCS_DIR/validation/khi_discussion.md."""
import glob
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from report_runs import run_deck

args = [a for a in sys.argv[1:] if a != "--reuse"]
reuse = "--reuse" in sys.argv
bin_dir, inputs, runs_dir, docs_dir = args[:4]
resolution = args[4] if len(args) > 4 else "0.5"


def n2d(n3d):
    return f"{np.pi * (3.0 * n3d / (4.0 * np.pi)) ** (2.0 / 3.0):.1f}"


# Section 2.3.1's 'standard' SPH: Gadget-2's (Springel 2005) constant viscosity with the
# Balsara limiter, no conductivity, no wake-up.
CUBIC = ["hydro.kernel=cubic_spline", f"hydro.neighbours={n2d(64)}"]
WC6 = ["hydro.kernel=wendland_c6", f"hydro.neighbours={n2d(295)}"]
CONSTANT_AV = ["viscosity.mode=constant"]
SWITCH_AV = ["viscosity.mode=cullen_dehnen"]
CONSTANT_AC = ["conductivity.mode=constant"]
NO_AC = ["conductivity.mode=off"]
CONFIGS = [
    ("SPH standard (cubic 64)", CUBIC + CONSTANT_AV + NO_AC + ["time.wake_up=false"]),
    ("SPH + conductivity", CUBIC + CONSTANT_AV + CONSTANT_AC + ["time.wake_up=false"]),
    ("SPH WC6 295", WC6 + CONSTANT_AV + CONSTANT_AC + ["time.wake_up=false"]),
    ("SPH + CD switch", WC6 + SWITCH_AV + CONSTANT_AC + ["time.wake_up=false"]),
    ("SPH + wake-up", WC6 + SWITCH_AV + CONSTANT_AC + ["time.wake_up=true"]),
    ("SPH + TDAC (deck)", []),
    ("MFM cubic 32", ["hydro.scheme=mfm", "hydro.kernel=cubic_spline",
                      f"hydro.neighbours={n2d(32)}"]),
    ("MFM cubic 50", ["hydro.scheme=mfm", "hydro.kernel=cubic_spline",
                      f"hydro.neighbours={n2d(50)}"]),
    ("MFM WC6 295 Springel", ["hydro.scheme=mfm"] + WC6 + ["mfm.limiter=springel"]),
    ("MFM WC6 295 GIZMO", ["hydro.scheme=mfm"] + WC6 + ["mfm.limiter=gizmo"]),
]
MAP_TIMES = (3.0, 4.0, 6.0, 7.0)


def run(name, sets):
    tag = name.replace(" ", "_").replace("+", "p").replace("(", "").replace(")", "")
    out = f"{runs_dir}/{tag}"
    common = [f"scene.initial_conditions.resolution={resolution}", "time.end=8.0",
              "output.snapshot_every=0.25"]
    seconds = run_deck(bin_dir, f"{inputs}/khi/beck_2015_2d.yaml", out, common + sets,
                       f"report_wall_seconds_res{resolution}", reuse)
    return out, seconds


def csv(out, name):
    return np.genfromtxt(f"{out}/{name}", delimiter=",", names=True)


def snapshot_at(out, t):
    for path in sorted(glob.glob(f"{out}/snapshot_*.hdf5")):
        f = h5py.File(path, "r")
        if abs(f["Header"].attrs["Time"] - t) < 1e-6:
            return f
    return None


results = []
for name, sets in CONFIGS:
    out, seconds = run(name, sets)
    results.append((name, out, seconds))
    print(f"{name}: {seconds:.0f} s", flush=True)

fig, axes = plt.subplots(len(results), len(MAP_TIMES), figsize=(12, 3 * len(results)))
for row, (name, out, _) in enumerate(results):
    for col, t in enumerate(MAP_TIMES):
        ax = axes[row][col]
        f = snapshot_at(out, t)
        if f is not None:
            x = f["PartType0/Coordinates"][:]
            rho = f["PartType0/Density"][:]
            ax.scatter(x[:, 0], x[:, 1], c=rho, s=0.3, cmap="viridis", vmin=3e-8, vmax=6.5e-8,
                       rasterized=True)
        ax.set_xlim(0, 256)
        ax.set_ylim(0, 256)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        if row == 0:
            ax.set_title(f"t = {t:g}")
        if col == 0:
            ax.set_ylabel(name, fontsize=8)
fig.tight_layout()
fig.savefig(f"{docs_dir}/img/khi_maps.png", dpi=90)

panels = [("khi_height.csv", "height", "billow height (3.1)"),
          ("khi_mode.csv", "mode_amplitude", "mode amplitude M (eq. 3.4)"),
          ("khi_energy.csv", "kinetic", "kinetic / initial (3.4)"),
          ("khi_energy.csv", "total", "total energy / initial - 1"),
          ("khi_energy.csv", "entropy_per_volume", "entropy per volume / initial - 1"),
          ("khi_width.csv", "interface_width", "interface width (3.5.1)"),
          ("khi_mixing.csv", "mixed_fraction", "mixed fraction (3.5.2)"),
          ("khi_energy.csv", "mean_log_entropy", "<ln A> (mass-weighted) - initial")]
fig, axes = plt.subplots(2, 4, figsize=(16, 7))
for (file, column, title), ax in zip(panels, axes.flat):
    for name, out, _ in results:
        d = csv(out, file)
        y = d[column]
        if column in ("kinetic",):
            y = y / y[0]
        if column in ("total", "entropy_per_volume"):
            y = y / y[0] - 1.0
        if column == "mean_log_entropy":
            y = y - y[0]
        ax.plot(d["time"], y, label=name, lw=1)
    if column == "mode_amplitude":
        ax.set_yscale("log")
    ax.axvline(3.39, color="k", ls=":", lw=0.6)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("t")
axes.flat[0].legend(fontsize=6)
fig.tight_layout()
fig.savefig(f"{docs_dir}/img/khi_curves.png", dpi=100)

rows = ["| configuration | max height | t of max | d ln M/dt (0.15..3.39) | "
        "mixed at t = 8 | width at t = 2 | total energy drift | wall s |",
        "|---|---|---|---|---|---|---|---|"]
for name, out, seconds in results:
    h, e, m, w = (csv(out, n) for n in ("khi_height.csv", "khi_energy.csv", "khi_mixing.csv",
                                          "khi_width.csv"))
    summary = dict(np.genfromtxt(f"{out}/khi_summary.csv", delimiter=",", names=True,
                                 dtype=None, encoding=None))
    k = int(np.nanargmax(h["height"]))
    w2 = w["interface_width"][np.argmin(np.abs(w["time"] - 2.0))]
    drift = e["total"][-1] / e["total"][0] - 1.0
    rows.append(f"| {name} | {h['height'][k]:.1f} | {h['time'][k]:.2f} | "
                f"{float(summary['mode_growth_rate']):.3f} | "
                f"{m['mixed_fraction'][-1]:.3f} | {w2:.1f} | {drift:.1e} | {seconds:.0f} |")

# The report: generated header, table and figures, then the hand-written discussion; written
# to a temporary name and renamed, so a failed run leaves the previous report in place.
discussion = open(f"{docs_dir}/validation/khi_discussion.md").read()
# The 3D intrinsic-viscosity table (docs/validation/khi_intrinsic_viscosity.py), if measured.
intrinsic_path = f"{docs_dir}/validation/khi_intrinsic_viscosity.md"
intrinsic = open(intrinsic_path).read() if os.path.exists(intrinsic_path) else "(not measured)"
report = f"""# KHI reproduction report

Generated by `scripts/khi-report` (docs/validation/khi_report.py); do not edit by hand: the
discussion comes from `docs/validation/khi_discussion.md`.

The thesis' sequence of SPH configurations (section 2.3) and its MFM runs (sections 2.4, 3)
on the 2D slice of the Beck et al. (2015) box, `inputs/khi/beck_2015_2d.yaml`, at resolution
{resolution} (it scales the particles per unit length: about {float(resolution) ** 2 * 98:.0f}k
particles against the slice's 98k at the thesis' spacing), to t = 8 with snapshots every 0.25.
Neighbour numbers are the 2D counts inside the support radius of the thesis' 3D numbers
(N_2D = pi (3 N_3D / 4 pi)^(2/3): 295 -> 54, 64 -> 19, 50 -> 16, 32 -> 12).
The full-resolution 3D decks for a GPU or a cluster node are `inputs/khi/beck_2015_3d.yaml`
and `inputs/khi/read_2010_3d.yaml`.

## Measured

""" + "\n".join(rows) + f"""

Columns: billow height (thesis 3.1), the least-squares growth rate of ln M (eq. 3.4) up to
tau_KH, the mixed fraction (3.5.2) at the end, the interface width (3.5.1) at t = 2, the
relative drift of the total energy, and the wall time on this machine (2 cores, OpenMP).

![density maps](../img/khi_maps.png)

![diagnostic curves](../img/khi_curves.png)

## Intrinsic viscosity in 3D (thesis section 3.6)

`scripts/khi-report --intrinsic-viscosity` (docs/validation/khi_intrinsic_viscosity.py): the
3D Beck et al. set-up at the thesis' spacing without perturbation, in a slab 8 x 128 x 8 kpc
(the layers 64 kpc thick), the erf fit of eq. 3.5 at t = 1, 2, 3, 4, and their mean.

{intrinsic}
{discussion}"""
target = f"{docs_dir}/validation/khi.md"
with open(target + ".tmp", "w") as f:
    f.write(report)
os.replace(target + ".tmp", target)
