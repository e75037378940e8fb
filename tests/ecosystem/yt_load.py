"""\\brief Loads billow snapshots with yt's Gadget HDF5 frontend and checks what it reads.

Compares yt's ("gas", "density") and particle positions with the raw datasets (h5py)."""
import sys

import h5py
import numpy as np
import yt

yt.set_log_level(40)


def unit_base():
    # yt adds keys to the dict it is given, so each load gets a fresh one.
    return {"UnitLength_in_cm": 1.0, "UnitMass_in_g": 1.0,
            "UnitVelocity_in_cm_per_s": 1.0, "UnitEnergy_in_cgs": 1.0}


for path in sys.argv[1:]:
    with h5py.File(path, "r") as f:
        raw_rho = f["PartType0/Density"][...]
        raw_pos = f["PartType0/Coordinates"][...]
        box = f["Header"].attrs["BoxLengths"]
    ds = yt.load(path, unit_base=unit_base())
    assert type(ds).__name__ == "GadgetHDF5Dataset", type(ds).__name__
    ad = ds.all_data()
    rho = ad["gas", "density"].to("g/cm**3").v
    pos = ad["PartType0", "Coordinates"].to("cm").v
    assert rho.shape == raw_rho.shape, (rho.shape, raw_rho.shape)
    # yt may reorder particles by its index: compare sorted values.
    assert np.array_equal(np.sort(rho), np.sort(raw_rho)), "density differs"
    assert np.allclose(np.sort(pos[:, 0]), np.sort(raw_pos[:, 0]), rtol=0, atol=0), "x differs"
    assert np.all(pos[:, :len(box)] < box) and np.all(pos >= 0.0), "positions outside the box"
    print(f"yt read {path}: {rho.size} particles, density {rho.min():.6g}..{rho.max():.6g}")
