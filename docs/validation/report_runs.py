"""\\brief What the report scripts share: running billow once per configuration, with the
wall time kept beside the output so that --reuse can skip a run that already finished."""
import os
import subprocess
import time


def run_deck(bin_dir, deck, out, sets, marker_name, reuse):
    """Runs `billow run DECK` into OUT with the --set overrides SETS (progress off); returns
    the wall seconds, or those of the earlier run when REUSE and OUT/MARKER_NAME exists."""
    marker = f"{out}/{marker_name}"
    if reuse and os.path.exists(marker):
        return float(open(marker).read())
    cmd = [f"{bin_dir}/billow", "run", deck, "--set", f"output.directory={out}",
           "--set", "output.progress=never"]
    for s in sets:
        cmd += ["--set", s]
    start = time.time()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    seconds = time.time() - start
    with open(marker, "w") as f:
        f.write(f"{seconds}\n")
    return seconds
