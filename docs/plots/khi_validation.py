"""\\brief The KHI and viscosity validation figures of docs/khi.md and docs/schemes/viscosity.md:
the linear-ramp growth (SPH, MFM) against Rayleigh's rate, the erf-fit viscosity of the shear
layer against the input nu of thesis table 4.1 (slope and intercept, as the thesis' figure 4.5),
the decaying shear wave, and the viscosity-threshold scan of thesis section 4.4 on the 2D Beck
et al. (2015) slice. Usage: khi_validation.py BUILD_BIN_DIR INPUTS_DIR OUT_IMG_DIR (about 25
minutes on 2 cores)."""
import glob
import os
import tempfile

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from billow_runs import img, run

SIGMA = 3.1733  # Rayleigh, src/analysis/LinearTheory.hpp
MFM = ("hydro.scheme=mfm", "hydro.kernel=cubic_spline", "hydro.neighbours=20")
TABLE_41 = [("2.5e-4", 7.345), ("5e-4", 14.690), ("7.5e-4", 22.035), ("1e-3", 29.380),
            ("1.5e-3", 44.071), ("2e-3", 58.761), ("2.5e-3", 73.451)]
tmp = tempfile.mkdtemp(prefix="billow_khi_")


def csv(out, name):
    return np.genfromtxt(f"{out}/{name}", delimiter=",", names=True)


def summary(out):
    rows = np.genfromtxt(f"{out}/khi_summary.csv", delimiter=",", names=True, dtype=None,
                         encoding=None)
    return {str(r[0]): float(r[1]) for r in rows}


def ramp_growth():
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for label, sets in (("SPH WC6 54", ()), ("MFM cubic 20", MFM)):
        out = f"{tmp}/ramp_{label.split()[0]}"
        run("khi/shear_ramp_2d.yaml", out, *sets)
        mode, energy, s = csv(out, "khi_mode.csv"), csv(out, "khi_energy.csv"), summary(out)
        ax[0].plot(mode["time"], np.log(mode["mode_amplitude"] / mode["mode_amplitude"][0]),
                   label=f"{label}: sigma = {s['mode_growth_rate']:.3f}")
        ax[1].plot(energy["time"], 0.5 * np.log(energy["kinetic_y"] / energy["kinetic_y"][0]),
                   label=f"{label}: sigma = {s['vy_energy_growth_rate']:.3f}")
        print(f"ramp {label}: sigma(M) {s['mode_growth_rate']:.4f}, "
              f"sigma(E_y) {s['vy_energy_growth_rate']:.4f}")
    t = np.linspace(0.4, 1.0, 2)
    for a, what in zip(ax, ("ln M / M(0)", "ln E_y / 2")):
        a.plot(t, SIGMA * (t - 0.4) + a.get_lines()[0].get_ydata()[8], "k--",
               label=f"Rayleigh sigma = {SIGMA:.3f}")
        a.axvspan(0.4, 1.0, color="0.9", zorder=0)
        a.set_xlabel("t")
        a.set_ylabel(what)
        a.legend(fontsize=8)
    fig.suptitle("Linear KHI on the SWIFT ramp set-up, 2D 128^2 (fit window shaded)")
    fig.tight_layout()
    fig.savefig(f"{img}/khi_ramp_growth.png", dpi=110)


def shear_layer(sets, name, fraction):
    out = f"{tmp}/layer_{name}_{fraction}"
    run("khi/shear_layer_2d.yaml", out, "scene.box=[8.0, 256.0]",
        "scene.initial_conditions.spacing=1.0", f"physical_viscosity.shear_fraction={fraction}",
        *sets)
    return out


def viscosity_fit():
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for label, sets, marker in (("SPH WC6 54", (), "o"), ("MFM cubic 20", MFM, "s")):
        name = label.split()[0]
        own = summary(shear_layer(sets, name, "0"))["nu_mean"]
        nu_in, nu_fit = [], []
        for fraction, nu in TABLE_41:
            out = shear_layer(sets, name, fraction)
            nu_in.append(nu)
            nu_fit.append(summary(out)["nu_mean"])
            if fraction == "1e-3" and name == "SPH":
                profiles = out
        slope, intercept = np.polyfit(nu_in, nu_fit, 1)
        print(f"shear layer {label}: own nu {own:.3f}; fitted = {slope:.4f} input + "
              f"{intercept:.3f}; " + ", ".join(f"{a:g}->{b:.2f}" for a, b in zip(nu_in, nu_fit)))
        ax[0].plot(nu_in, nu_fit, marker, label=f"{label}: {slope:.3f} nu + {intercept:.2f} "
                   f"(own nu {own:.2f})")
    x = np.array([0.0, 75.0])
    ax[0].plot(x, x, "k-", lw=0.8, label="fitted = input")
    ax[0].plot(x, 1.0119 * x + 3.5, "k--", lw=0.8, label="thesis fig. 4.5: 1.012 nu + 3.5")
    ax[0].set_xlabel("input nu (thesis table 4.1)")
    ax[0].set_ylabel("erf-fit nu (eq. 3.5), mean of t = 1..4")
    ax[0].legend(fontsize=7)
    from scipy.special import erf
    for path in sorted(glob.glob(f"{profiles}/snapshot_*.hdf5"))[1:]:
        f = h5py.File(path, "r")
        t = f["Header"].attrs["Time"]
        y = f["PartType0/Coordinates"][:, 1] - 128.0 - 64.0
        v = f["PartType0/Velocities"][:, 0]
        keep = np.abs(y) < 40
        ax[1].plot(y[keep], v[keep], ".", ms=1)
        yy = np.linspace(-40, 40, 200)
        ax[1].plot(yy, 40 * erf(yy / (2 * np.sqrt(29.38 * t))), "k-", lw=0.6)
    ax[1].set_xlabel("y' - y_int")
    ax[1].set_ylabel("v_x")
    ax[1].set_title("SPH, nu = 29.38: particles and the exact erf at t = 1..4", fontsize=9)
    fig.tight_layout()
    fig.savefig(f"{img}/khi_viscosity_fit.png", dpi=110)


def shear_wave():
    fig, ax = plt.subplots(figsize=(5, 4))
    k = 2 * np.pi / 64
    for fraction, nu in (("2.5e-4", 7.345), ("1e-3", 29.38), ("2e-3", 58.76)):
        for label, sets, style in (("SPH", (), "o"), ("MFM", MFM, "x")):
            out = f"{tmp}/wave_{label}_{fraction}"
            run("khi/shear_wave_2d.yaml", out, f"physical_viscosity.shear_fraction={fraction}",
                "output.snapshot_every=0.1", *sets)
            t, A = [], []
            for path in sorted(glob.glob(f"{out}/snapshot_*.hdf5")):
                f = h5py.File(path, "r")
                t.append(f["Header"].attrs["Time"])
                A.append(2 * np.mean(f["PartType0/Velocities"][:, 0] *
                                     np.sin(k * f["PartType0/Coordinates"][:, 1])))
            ax.plot(t, A, style, ms=4, label=f"{label}, nu = {nu}")
        tt = np.linspace(0, 1, 50)
        ax.plot(tt, np.exp(-nu * k * k * tt), "k-", lw=0.7)
    ax.set_xlabel("t")
    ax.set_ylabel("amplitude / initial")
    ax.set_title("Decaying shear wave, 48^2 (lines: exp(-nu k^2 t))", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{img}/khi_shear_wave.png", dpi=110)


def threshold_scan():
    """Thesis section 4.4: the fraction of eta at which the growth of M turns negative, on
    the 2D slice at resolution 0.5 (SPH WC6 54, CD, TDAC), t <= tau_KH, fit from t = 0.15."""
    fractions = ["0", "5e-4", "1e-3", "1.5e-3", "2e-3", "2.5e-3", "5e-3"]
    nu_of = dict(TABLE_41 + [("0", 0.0), ("5e-3", 146.902)])
    rates = []
    for fraction in fractions:
        out = f"{tmp}/threshold_{fraction}"
        sets = ["scene.initial_conditions.resolution=0.5", "time.end=3.39",
                "output.snapshot_every=0.1"]
        if fraction != "0":
            sets += ["physical_viscosity.mode=braginskii", "physical_viscosity.temperature=3e7",
                     f"physical_viscosity.shear_fraction={fraction}"]
        run("khi/beck_2015_2d.yaml", out, *sets)
        rates.append(summary(out)["mode_growth_rate"])
        print(f"threshold scan: fraction {fraction} (nu {nu_of[fraction]}): d ln M / dt = "
              f"{rates[-1]:.4f}")
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot([nu_of[f] for f in fractions], rates, "o-")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.axvspan(44.071, 58.761, color="0.85", label="thesis bracket (1.5e-3 .. 2e-3)")
    ax.axvline(48.27, color="r", ls="--", lw=0.8, label="eq. 4.39: 48.27")
    ax.set_xlabel("nu (mean density)")
    ax.set_ylabel("d ln M / dt over [0.15, tau_KH]")
    ax.set_title("Viscosity threshold, 2D Beck slice at resolution 0.5", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{img}/khi_threshold.png", dpi=110)


os.makedirs(img, exist_ok=True)
shear_wave()
ramp_growth()
viscosity_fit()
threshold_scan()
