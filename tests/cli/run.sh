#!/usr/bin/env bash
# \brief The default deck runs and writes its outputs; results are bitwise independent of the
# OpenMP thread count (deterministic gather loops and reductions) and of the neighbour list's
# form (hydro.neighbour_list: indices, bits, cells).
source "$(dirname "$0")/common.sh"

"$billow" info > info.txt || fail "info failed"
grep -q "^Kokkos " info.txt || fail "info lacks the Kokkos version"
grep -q "^ExecutionSpace " info.txt || fail "info lacks the execution space"

small=(--set scene.box=[12.0,12.0,12.0] --set time.end=2.0 --set output.snapshot_every=1.0)
OMP_NUM_THREADS=1 "$billow" run "${small[@]}" --set output.directory=one > one.log ||
    fail "run with 1 thread failed: $(cat one.log)"
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" --set output.directory=two > two.log ||
    fail "run with 2 threads failed: $(cat two.log)"
for f in run.yaml diagnostics.csv snapshot_0000.hdf5 snapshot_0001.hdf5 snapshot_0002.hdf5; do
    [ -s "one/$f" ] || fail "missing output one/$f"
done
ls one | grep -q '\.tmp' && fail "temporary files left behind"
grep -qF "density check" one.log || fail "no density check printed"
grep -qF "hydro: {scheme: sph" one.log || fail "resolved deck not logged at start: $(head -5 one.log)"
"$billow" run "${small[@]}" --set output.directory=progress --set output.progress=always > progress.log
grep -qE "^step 1 .*updates/s$" progress.log || fail "no plain progress line: $(cat progress.log)"
grep -q $'\r' progress.log && fail "progress redraws with carriage returns when not on a terminal"
steps=$(tail -1 one/diagnostics.csv | cut -d, -f2)
[ "$steps" -ge 20 ] || fail "the thread comparison should cover at least 20 steps, ran $steps"
same_results one two
# The list's two forms hold the same pairs in the same order: the same results to the bit.
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" --set hydro.neighbour_list=bits \
    --set output.directory=bits > bits.log || fail "run with a bit list failed: $(cat bits.log)"
same_results one bits
# A Cells list tests each pass' stencil candidates again, on the build's positions: the same
# rows, so again the same bits.
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" --set hydro.neighbour_list=cells \
    --set output.directory=cells > cells.log || fail "run with a Cells list failed: $(cat cells.log)"
same_results one cells
# The same for MFM (cubic spline, 32 neighbours): its flux pass is gather-form too.
mfm=(--set hydro.scheme=mfm --set hydro.kernel=cubic_spline --set hydro.neighbours=32)
OMP_NUM_THREADS=1 "$billow" run "${small[@]}" "${mfm[@]}" --set output.directory=mfm_one > mfm_one.log ||
    fail "MFM run with 1 thread failed: $(cat mfm_one.log)"
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" "${mfm[@]}" --set output.directory=mfm_two > mfm_two.log ||
    fail "MFM run with 2 threads failed: $(cat mfm_two.log)"
steps=$(tail -1 mfm_one/diagnostics.csv | cut -d, -f2)
[ "$steps" -ge 20 ] || fail "the MFM thread comparison should cover at least 20 steps, ran $steps"
same_results mfm_one mfm_two
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" "${mfm[@]}" --set hydro.neighbour_list=bits \
    --set output.directory=mfm_bits > mfm_bits.log ||
    fail "MFM run with a bit list failed: $(cat mfm_bits.log)"
same_results mfm_one mfm_bits
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" "${mfm[@]}" --set hydro.neighbour_list=cells \
    --set output.directory=mfm_cells > mfm_cells.log ||
    fail "MFM run with a Cells list failed: $(cat mfm_cells.log)"
same_results mfm_one mfm_cells
# A snapshot is a valid IC file: restart from it with the same deck.
# Without time.begin the run continues at the snapshot's Time (2.0).
"$billow" run "${small[@]}" --set output.directory=again \
    --set "scene.initial_conditions={file: one/snapshot_0002.hdf5}" \
    --set time.end=2.5 > again.log || fail "snapshot rejected as IC: $(cat again.log)"
grep -qE "^  begin: 2$" again/run.yaml || fail "restart did not start at the snapshot time: $(grep begin again/run.yaml)"
/usr/bin/python3 - <<'PY' || fail "SmoothingLength changed through a snapshot -> IC round trip"
import h5py, numpy as np
# Compared by particle: the restart reorders particles into its own cell order.
a = h5py.File("one/snapshot_0002.hdf5", "r")["PartType0"]
b = h5py.File("again/snapshot_0000.hdf5", "r")["PartType0"]
ha = a["SmoothingLength"][...][np.argsort(a["ParticleIDs"][...])]
hb = b["SmoothingLength"][...][np.argsort(b["ParticleIDs"][...])]
assert np.array_equal(ha, hb), np.abs(ha - hb).max()
PY

# A SWIFT makeIC.py-style file: vector BoxSize, float32 fields, uint64 IDs, extra attributes.
/usr/bin/python3 - <<'PY'
import h5py, numpy as np
n = 16
pos = np.zeros((n * n, 3))
g = (np.arange(n) + 0.5) / n
pos[:, 0], pos[:, 1] = [a.ravel() for a in np.meshgrid(g, g, indexing="ij")]
with h5py.File("swift_ics.hdf5", "w") as f:
    h = f.create_group("Header")
    h.attrs["BoxSize"] = [1.0, 1.0, 1.0]
    h.attrs["NumPart_Total"] = [n * n, 0, 0, 0, 0, 0]
    h.attrs["NumPart_Total_HighWord"] = [0, 0, 0, 0, 0, 0]
    h.attrs["Flag_Entropy_ICs"] = 0
    h.attrs["Dimension"] = 2
    h.attrs["Time"] = 0.0
    p = f.create_group("PartType0")
    p["Coordinates"] = pos
    p["Velocities"] = np.zeros((n * n, 3), dtype=np.float32)
    p["Masses"] = np.full(n * n, 1.0 / n**2, dtype=np.float32)
    p["InternalEnergy"] = np.full(n * n, 1.5, dtype=np.float32)
    p["SmoothingLength"] = np.full(n * n, 1.2 / n, dtype=np.float32)
    p["ParticleIDs"] = np.arange(1, n * n + 1, dtype=np.uint64)
PY
cat > swift.yaml <<'YAML'
scene:
  dimension: 2
  initial_conditions: {file: swift_ics.hdf5}
hydro: {kernel: cubic_spline, neighbours: 20}
time: {end: 0.0}
output: {directory: swift}
YAML
"$billow" run swift.yaml > swift.log 2>&1 || fail "SWIFT-style ICs rejected: $(cat swift.log)"
/usr/bin/python3 - <<'PY' || fail "SWIFT-style ICs not carried into the snapshot"
import h5py, numpy as np
with h5py.File("swift/snapshot_0000.hdf5", "r") as f:
    assert list(f["Header"].attrs["BoxLengths"]) == [1.0, 1.0]
    assert f["PartType0/Masses"].shape == (256,)
    # h comes from the file, then the h iteration makes every support hold 20 neighbours.
    H = f["PartType0/SmoothingLength"][...]
    assert np.allclose(H, H[0]) and abs(H[0] / (np.sqrt(20 / np.pi) / 16) - 1) < 0.05, H[:4]
    assert sorted(f["PartType0/ParticleIDs"][...]) == list(range(1, 257))
PY
finish
