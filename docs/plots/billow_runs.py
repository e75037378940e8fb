"""\\brief What the validation figure scripts share: running billow on a deck from the repo and
reading the exact reference profiles. Each script takes BUILD_BIN_DIR INPUTS_DIR OUT_IMG_DIR."""
import io
import subprocess
import sys

import h5py
import numpy as np

bin_dir, inputs, img = sys.argv[1:4]


def run(deck, out, *sets):
    """Runs billow on inputs/DECK into OUT with --set overrides; returns the last snapshot's gas."""
    args = [f"{bin_dir}/billow", "run", f"{inputs}/{deck}", "--set", f"output.directory={out}",
            "--set", "output.progress=never"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    return h5py.File(f"{out}/snapshot_0001.hdf5", "r")["PartType0"]


def exact(*args):
    """The exact profile billow_exact_profiles prints for ARGS, as a named array."""
    text = subprocess.run([f"{bin_dir}/billow_exact_profiles", *args], check=True,
                          capture_output=True, text=True).stdout
    return np.genfromtxt(io.StringIO(text), delimiter=",", names=True)
