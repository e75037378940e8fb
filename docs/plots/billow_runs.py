"""\\brief What the validation figure scripts share: running billow on a deck from the repo and
reading the exact reference profiles. Each script takes BUILD_BIN_DIR INPUTS_DIR OUT_IMG_DIR."""
import io
import os
import subprocess
import sys

import h5py
import numpy as np

# The one way the documentation's scripts run billow (docs/validation/report_runs.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
from report_runs import run_deck  # noqa: E402

bin_dir, inputs, img = sys.argv[1:4]


def run(deck, out, *sets):
    """Runs billow on inputs/DECK into OUT with --set overrides; returns the last snapshot's gas."""
    run_deck(bin_dir, f"{inputs}/{deck}", out, sets, "wall_seconds.txt", reuse=False)
    return h5py.File(f"{out}/snapshot_0001.hdf5", "r")["PartType0"]


def exact(*args):
    """The exact profile billow_exact_profiles prints for ARGS, as a named array."""
    text = subprocess.run([f"{bin_dir}/billow_exact_profiles", *args], check=True,
                          capture_output=True, text=True).stdout
    return np.genfromtxt(io.StringIO(text), delimiter=",", names=True)
