"""\\brief Validation figures of docs/schemes/sph.md: Sod 1D and Sedov 3D profiles against the
exact solutions, and Gresho L1(v_phi) against resolution. Runs billow on the validation decks.
Usage: sph_validation.py BUILD_BIN_DIR INPUTS_DIR OUT_IMG_DIR"""
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from billow_runs import exact, img, run

tmp = tempfile.mkdtemp()

# Sod 1D
p = run("sod/sod_1d.yaml", f"{tmp}/sod")
ref = exact("sod", "1.4", "0.2", "1.0")
fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
x = p["Coordinates"][:, 0]
for ax, (name, data, key) in zip(axes, [("density", p["Density"][:], "rho"),
                                        ("velocity", p["Velocities"][:, 0], "u"),
                                        ("pressure", p["Pressure"][:], "p")]):
    ax.plot(x, data, ".", ms=2, label="billow SPH (Wendland C6, 8 neighbours)")
    ax.plot(ref["x"], ref[key], "k-", lw=1, label="exact")
    ax.set_xlim(0.5, 1.5)
    ax.set_xlabel("x")
    ax.set_title(name)
axes[0].legend(fontsize=8)
fig.suptitle("Sod shock tube, 1D, gamma = 1.4, t = 0.2")
fig.tight_layout()
fig.savefig(f"{img}/sph_sod_1d.png", dpi=110)

# Sedov 3D
p = run("sedov/sedov_3d.yaml", f"{tmp}/sedov")
ref = exact("sedov", "1.6666666666666667", "0.05")
r = np.sqrt(((p["Coordinates"][:] - 0.5) ** 2).sum(1))
fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
v_r = ((p["Coordinates"][:] - 0.5) * p["Velocities"][:]).sum(1) / np.maximum(r, 1e-12)
for ax, (name, data, key) in zip(axes, [("density", p["Density"][:], "rho"),
                                        ("radial velocity", v_r, "v_r"),
                                        ("pressure", p["Pressure"][:], "p")]):
    ax.plot(r, data, ".", ms=1, alpha=0.3, label="billow SPH (32^3, Wendland C6, 100)")
    ax.plot(ref["r"], ref[key], "k-", lw=1, label="similarity solution")
    ax.set_xlim(0, 0.5)
    ax.set_xlabel("r")
    ax.set_title(name)
axes[0].legend(fontsize=8)
fig.suptitle("Sedov-Taylor blast, 3D, gamma = 5/3, t = 0.05")
fig.tight_layout()
fig.savefig(f"{img}/sph_sedov_3d.png", dpi=110)

# Gresho L1 against resolution
fig, ax = plt.subplots(figsize=(5, 4))
for kernel, ngb, label in [("wendland_c6", 60, "Wendland C6, 60 neighbours"),
                           ("cubic_spline", 20, "cubic spline, 20 neighbours")]:
    dxs, l1 = [], []
    for n in (24, 32, 48):
        p = run("gresho/gresho_2d.yaml", f"{tmp}/gresho_{kernel}_{n}",
                f"scene.initial_conditions.spacing={1.0 / n!r}", f"hydro.kernel={kernel}",
                f"hydro.neighbours={ngb}", "time.step_mode=global")
        x = p["Coordinates"][:, :2] - 0.5
        v = p["Velocities"][:, :2]
        rr = np.sqrt((x ** 2).sum(1))
        v_phi = (-x[:, 1] * v[:, 0] + x[:, 0] * v[:, 1]) / np.maximum(rr, 1e-12)
        ex = np.where(rr < 0.2, 5 * rr, np.where(rr < 0.4, 2 - 5 * rr, 0.0))
        V = p["Masses"][:] / p["Density"][:]
        dxs.append(1.0 / n)
        l1.append((V * np.abs(v_phi - ex)).sum() / V.sum())
    ax.loglog(dxs, l1, "o-", label=label)
ax.set_xlabel("lattice spacing")
ax.set_ylabel("L1(v_phi) at t = 1")
ax.legend(fontsize=8)
ax.set_title("Gresho-Chan vortex, 2D")
fig.tight_layout()
fig.savefig(f"{img}/sph_gresho.png", dpi=110)
print(f"wrote {img}/sph_sod_1d.png, sph_sedov_3d.png, sph_gresho.png")
