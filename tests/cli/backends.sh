#!/usr/bin/env bash
# \brief Back-end portability: the same deck run by two billow binaries built on different
# Kokkos back ends (e.g. the Serial sanitizer build and the OpenMP release build) gives the same
# bits. Gather-form passes and blocked sums make that possible; the builds differ in
# optimisation level too, so this also shows no -O-dependent floating-point contraction.
# Usage: backends.sh BILLOW_A BILLOW_B
source "$(dirname "$0")/common.sh"
second="$2"
args=(--set scene.box=[10.0,10.0,10.0] --set time.end=2.0 --set output.snapshot_every=1.0
      --set output.progress=never)
"$billow" run "${args[@]}" --set output.directory=a > a.log || fail "first binary: $(cat a.log)"
"$second" run "${args[@]}" --set output.directory=b > b.log || fail "second binary: $(cat b.log)"
echo "first:  $("$billow" info | grep ExecutionSpace)"
echo "second: $("$second" info | grep ExecutionSpace)"
cmp -s a/diagnostics.csv b/diagnostics.csv || fail "diagnostics.csv differ"
for k in 0000 0001 0002; do
    h5diff -q "a/snapshot_$k.hdf5" "b/snapshot_$k.hdf5" /PartType0 ||
        fail "snapshot_$k particle data differ"
done
finish
