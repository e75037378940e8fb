#!/usr/bin/env bash
# \brief The default deck runs and writes its outputs; results are bitwise independent of the
# OpenMP thread count (deterministic gather loops and reductions).
source "$(dirname "$0")/common.sh"

"$billow" info > info.txt || fail "info failed"
grep -q "^Kokkos " info.txt || fail "info lacks the Kokkos version"
grep -q "^ExecutionSpace " info.txt || fail "info lacks the execution space"

small=(--set scene.box=[12.0,12.0,12.0] --set time.end=1.0 --set output.snapshot_every=0.5)
OMP_NUM_THREADS=1 "$billow" run "${small[@]}" --set output.directory=one > one.log ||
    fail "run with 1 thread failed: $(cat one.log)"
OMP_NUM_THREADS=2 "$billow" run "${small[@]}" --set output.directory=two > two.log ||
    fail "run with 2 threads failed: $(cat two.log)"
for f in run.yaml diagnostics.csv snapshot_0000.hdf5 snapshot_0001.hdf5 snapshot_0002.hdf5; do
    [ -s "one/$f" ] || fail "missing output one/$f"
done
ls one | grep -q '\.tmp' && fail "temporary files left behind"
grep -qF "density check" one.log || fail "no density check printed"
cmp -s one/diagnostics.csv two/diagnostics.csv || fail "diagnostics differ between 1 and 2 threads"
for k in 0000 0001 0002; do
    h5diff -q "one/snapshot_$k.hdf5" "two/snapshot_$k.hdf5" /PartType0 ||
        fail "snapshot_$k particle data differ between 1 and 2 threads"
done
# A snapshot is a valid IC file: restart from it with the same deck.
"$billow" run "${small[@]}" --set output.directory=again \
    --set "scene.initial_conditions={file: one/snapshot_0002.hdf5}" --set time.begin=1.0 \
    --set time.end=1.5 > again.log || fail "snapshot rejected as IC: $(cat again.log)"
finish
