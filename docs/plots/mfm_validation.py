"""\\brief Validation figures of docs/schemes/mfm.md: the Sod 1D tube with MFM and SPH against the
exact solution, Toro's test 3 with MFM, and Gresho L1(v_phi) against resolution for both
schemes. Runs billow on the validation decks.
Usage: mfm_validation.py BUILD_BIN_DIR INPUTS_DIR OUT_IMG_DIR"""
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from billow_runs import exact, img, run

def tube_figure(runs, ref, title, path, xlim):
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, (name, key) in zip(axes, [("density", "rho"), ("velocity", "u"),
                                      ("pressure", "p")]):
        for label, p, style in runs:
            x = p["Coordinates"][:, 0]
            data = {"rho": p["Density"][:], "u": p["Velocities"][:, 0],
                    "p": p["Pressure"][:]}[key]
            ax.plot(x, data, style, ms=2, label=label)
        ax.plot(ref["x"], ref[key], "k-", lw=1, label="exact")
        ax.set_xlim(*xlim)
        ax.set_xlabel("x")
        ax.set_title(name)
    axes[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


tmp = tempfile.mkdtemp()

sod = exact("sod", "1.4", "0.2", "1.0")
tube_figure([("SPH (Wendland C6, 8)", run("sod/sod_1d.yaml", f"{tmp}/sph",
                                          "time.step_mode=global"), "."),
             ("MFM (cubic spline, 4, Springel, HLLC)", run("mfm/sod_1d.yaml", f"{tmp}/mfm"), "x")],
            sod, "Sod shock tube, 1D, gamma = 1.4, t = 0.2, 400 particles per unit length",
            f"{img}/mfm_sod_1d.png", (0.5, 1.5))

toro3 = exact("tube", "1.4", "0.012", "1.0", "1", "0", "1000", "1", "0", "0.01")
tube_figure([("MFM Springel", run("mfm/toro_test3.yaml", f"{tmp}/t3s"), "."),
             ("MFM GIZMO", run("mfm/toro_test3.yaml", f"{tmp}/t3g", "mfm.limiter=gizmo"), "x")],
            toro3, "Toro's test 3 (p_L / p_R = 1e5), gamma = 1.4, t = 0.012",
            f"{img}/mfm_toro3.png", (0.6, 1.4))


def gresho_l1(p):
    x = p["Coordinates"][:, 0] - 0.5
    y = p["Coordinates"][:, 1] - 0.5
    r = np.hypot(x, y)
    v = p["Velocities"][:]
    v_phi = np.where(r > 0, (-y * v[:, 0] + x * v[:, 1]) / np.maximum(r, 1e-300), 0.0)
    exact_v = np.where(r < 0.2, 5 * r, np.where(r < 0.4, 2 - 5 * r, 0.0))
    V = p["Masses"][:] / p["Density"][:]
    return np.sum(V * np.abs(v_phi - exact_v)) / np.sum(V)


dx = np.array([1 / 24, 1 / 32, 1 / 48])
fig, ax = plt.subplots(figsize=(5.5, 4))
for scheme, marker in [("sph", "o-"), ("mfm", "s-")]:
    l1 = [gresho_l1(run("gresho/gresho_2d.yaml", f"{tmp}/g{scheme}{k}", f"hydro.scheme={scheme}",
                        f"scene.initial_conditions.spacing={d!r}", "time.step_mode=global"))
          for k, d in enumerate(dx)]
    slope = np.polyfit(np.log(dx), np.log(l1), 1)[0]
    ax.loglog(1 / dx, l1, marker, label=f"{scheme.upper()}, Wendland C6 60 (slope {slope:.2f})")
ax.set_xlabel("particles per unit length")
ax.set_ylabel("L1(v_phi) at t = 1")
ax.set_title("Gresho-Chan vortex, 2D")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(f"{img}/mfm_gresho.png", dpi=110)
