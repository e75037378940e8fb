#!/usr/bin/env bash
# \brief Ecosystem: yt's Gadget frontend opens billow snapshots (3D and a non-cubic 2D box).
source "$(dirname "$0")/../cli/common.sh"
"$billow" run --set scene.box=[8.0,8.0,8.0] --set time.end=0.5 --set output.directory=yt3d \
    --set output.progress=never > run3d.log || fail "3D run failed: $(cat run3d.log)"
cat > deck2d.yaml <<'YAML'
scene:
  dimension: 2
  box: [6.0, 3.0]
  initial_conditions: {generator: lattice, spacing: 0.125, velocity: [0.1, 0.0]}
hydro: {kernel: cubic_spline, neighbours: 20}
time: {end: 0.5}
output: {directory: yt2d, progress: never}
YAML
"$billow" run deck2d.yaml > run2d.log || fail "2D run failed: $(cat run2d.log)"
/usr/bin/python3 "$(dirname "$0")/yt_load.py" yt3d/snapshot_0001.hdf5 yt2d/snapshot_0001.hdf5 ||
    fail "yt could not read the snapshots"
finish
