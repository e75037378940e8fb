"""\\brief The KHI reproduction report's figures and tables (docs/validation/khi.md): the thesis'
sequence of SPH configurations (section 2.3: standard, + conductivity, Wendland C6 295, + the
viscosity switch, + wake-up) and its MFM runs (cubic spline 32 and 50, Wendland C6 295 with both
limiters) on the 2D slice of the Beck et al. (2015) box (inputs/khi/beck_2015_2d.yaml) to t = 8:
density maps at t = 3, 4, 6, 7 (thesis figures 2.2-2.11 in kind) and the diagnostic curves
(figures 3.2-3.14 in kind), plus a table per configuration.

Neighbour numbers map to 2D at the same support radius in lattice spacings: N_2D =
pi (3 N_3D / (4 pi))^(2/3) (295 -> 54, 150 -> 34, 64 -> 19, 50 -> 16, 32 -> 12).

Usage: khi_report.py BUILD_BIN_DIR INPUTS_DIR OUT_DIR [RESOLUTION]; RESOLUTION 0.5 (25k
particles; about 45 minutes on 2 cores) by default, 0.25 for a 10-minute look. Writes
OUT_DIR/khi_maps.png, khi_curves.png and khi_tables.md."""
import glob
import subprocess
import sys
import time

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

bin_dir, inputs, out_dir = sys.argv[1:4]
resolution = sys.argv[4] if len(sys.argv) > 4 else "0.5"


def n2d(n3d):
    return f"{np.pi * (3.0 * n3d / (4.0 * np.pi)) ** (2.0 / 3.0):.1f}"


STANDARD = ["hydro.kernel=cubic_spline", f"hydro.neighbours={n2d(64)}",
            "viscosity.mode=constant", "viscosity.balsara=false", "conductivity.mode=off",
            "time.wake_up=false"]
WC6 = ["hydro.kernel=wendland_c6", f"hydro.neighbours={n2d(295)}"]
CONFIGS = [
    ("SPH standard (cubic 64)", STANDARD),
    ("SPH + conductivity", STANDARD[:4] + ["conductivity.mode=constant", "time.wake_up=false"]),
    ("SPH WC6 295", WC6 + STANDARD[2:4] + ["conductivity.mode=constant", "time.wake_up=false"]),
    ("SPH + CD switch", WC6 + ["viscosity.mode=cullen_dehnen", "conductivity.mode=constant",
                               "time.wake_up=false"]),
    ("SPH + wake-up", WC6 + ["viscosity.mode=cullen_dehnen", "conductivity.mode=constant",
                             "time.wake_up=true"]),
    ("MFM cubic 32", ["hydro.scheme=mfm", "hydro.kernel=cubic_spline",
                      f"hydro.neighbours={n2d(32)}"]),
    ("MFM cubic 50", ["hydro.scheme=mfm", "hydro.kernel=cubic_spline",
                      f"hydro.neighbours={n2d(50)}"]),
    ("MFM WC6 295 Springel", ["hydro.scheme=mfm"] + WC6 + ["mfm.limiter=springel"]),
    ("MFM WC6 295 GIZMO", ["hydro.scheme=mfm"] + WC6 + ["mfm.limiter=gizmo"]),
]
MAP_TIMES = (3.0, 4.0, 6.0, 7.0)


def run(name, sets):
    out = f"{out_dir}/run_{name.replace(' ', '_').replace('+', 'p')}"
    args = [f"{bin_dir}/billow", "run", f"{inputs}/khi/beck_2015_2d.yaml",
            "--set", f"output.directory={out}", "--set", "output.progress=never",
            "--set", f"scene.initial_conditions.resolution={resolution}",
            "--set", "time.end=8.0", "--set", "output.snapshot_every=0.25"]
    for s in sets:
        args += ["--set", s]
    start = time.time()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    return out, time.time() - start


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
fig.savefig(f"{out_dir}/khi_maps.png", dpi=90)

panels = [("khi_height.csv", "height", "billow height (3.1)"),
          ("khi_mode.csv", "mode_amplitude", "mode amplitude M (eq. 3.4)"),
          ("khi_energy.csv", "kinetic", "kinetic / initial (3.4)"),
          ("khi_energy.csv", "total", "total energy / initial - 1"),
          ("khi_energy.csv", "entropy_per_volume", "entropy per volume / initial - 1"),
          ("khi_width.csv", "interface_width", "interface width (3.5.1)"),
          ("khi_mixing.csv", "mixed_fraction", "mixed fraction (3.5.2)")]
fig, axes = plt.subplots(2, 4, figsize=(16, 7))
for (file, column, title), ax in zip(panels, axes.flat):
    for name, out, _ in results:
        d = csv(out, file)
        y = d[column]
        if column in ("kinetic",):
            y = y / y[0]
        if column in ("total", "entropy_per_volume"):
            y = y / y[0] - 1.0
        ax.plot(d["time"], y, label=name, lw=1)
    if column == "mode_amplitude":
        ax.set_yscale("log")
    ax.axvline(3.39, color="k", ls=":", lw=0.6)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("t")
axes.flat[-1].axis("off")
axes.flat[0].legend(fontsize=6)
fig.tight_layout()
fig.savefig(f"{out_dir}/khi_curves.png", dpi=100)

with open(f"{out_dir}/khi_tables.md", "w") as table:
    table.write(f"Resolution {resolution} (generated by docs/validation/khi_report.py)\n\n")
    table.write("| configuration | max height | t of max | d ln M/dt (0.15..3.39) | "
                "mixed at t = 8 | width at t = 2 | total energy drift | wall s |\n")
    table.write("|---|---|---|---|---|---|---|---|\n")
    for name, out, seconds in results:
        h, e, m, w = (csv(out, n) for n in ("khi_height.csv", "khi_energy.csv",
                                              "khi_mixing.csv", "khi_width.csv"))
        summary = dict(np.genfromtxt(f"{out}/khi_summary.csv", delimiter=",", names=True,
                                     dtype=None, encoding=None))
        k = int(np.nanargmax(h["height"]))
        w2 = w["interface_width"][np.argmin(np.abs(w["time"] - 2.0))]
        drift = e["total"][-1] / e["total"][0] - 1.0
        table.write(f"| {name} | {h['height'][k]:.1f} | {h['time'][k]:.2f} | "
                    f"{float(summary['mode_growth_rate']):.3f} | {m['mixed_fraction'][-1]:.3f} | "
                    f"{w2:.1f} | {drift:.1e} | {seconds:.0f} |\n")
