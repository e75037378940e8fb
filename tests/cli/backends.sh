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
same_results a b
# MFM (cubic spline, 32 neighbours) on the same deck.
mfm=(--set hydro.scheme=mfm --set hydro.kernel=cubic_spline --set hydro.neighbours=32)
"$billow" run "${args[@]}" "${mfm[@]}" --set output.directory=mfm_a > mfm_a.log ||
    fail "first binary, MFM: $(cat mfm_a.log)"
"$second" run "${args[@]}" "${mfm[@]}" --set output.directory=mfm_b > mfm_b.log ||
    fail "second binary, MFM: $(cat mfm_b.log)"
steps=$(tail -1 mfm_a/diagnostics.csv | cut -d, -f2)
[ "$steps" -ge 20 ] || fail "the MFM comparison should cover at least 20 steps, ran $steps"
same_results mfm_a mfm_b
# Physical viscosity in both schemes: a 3D shear wave (the sanitizer build has 1D and 3D).
cat > viscous.yaml <<YAML
scene:
  dimension: 3
  box: [1.0, 1.0, 1.0]
  initial_conditions: {generator: shear_wave, spacing: 0.125, amplitude: 0.05}
hydro: {kernel: wendland_c6, neighbours: 50}
physical_viscosity: {mode: constant, shear_viscosity: 0.01}
time: {end: 0.2}
output: {progress: never, snapshot_every: 0.1}
YAML
for scheme in sph mfm; do
    "$billow" run viscous.yaml --set hydro.scheme=$scheme --set output.directory=visc_${scheme}_a \
        > visc.log || fail "first binary, viscous $scheme: $(cat visc.log)"
    "$second" run viscous.yaml --set hydro.scheme=$scheme --set output.directory=visc_${scheme}_b \
        > visc.log || fail "second binary, viscous $scheme: $(cat visc.log)"
    same_results visc_${scheme}_a visc_${scheme}_b
done
finish
