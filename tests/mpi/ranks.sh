#!/usr/bin/env bash
# \brief The same deck on 1, 2, 3 and 4 MPI ranks gives the answer of one rank: every particle
# field of the last snapshot within 1e-12 relative (h5diff), and every column of
# diagnostics.csv within 1e-12 of its scale. List rows are ordered by cell and particle ID, so
# the gather sums see the same operands in the same order on any decomposition and the fields
# come out bitwise equal; only the global totals (summed per rank, then in rank order) may
# differ in the last bits. Decks: the 3D Sod tube (SPH, global steps) and the 2D KHI of McNally
# et al. with SPH (Cullen-Dehnen, time-dependent conduction, block steps with the wake-up
# limiter) and with MFM (block steps), 20 steps each, both also without a list
# (hydro.neighbour_list: cells), and the Sod tube again from the first
# 1-rank snapshot as IC file, which each rank reads its share of in parallel. Snapshots are
# written collectively (parallel HDF5); yt reads the 4-rank Sod snapshot.
# Usage: ranks.sh BILLOW MPIRUN
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root_dir/tests/cli/common.sh"
mpirun="$2"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

run_on() { # NAME RANKS DECK ARGS...
    local name=$1 ranks=$2 deck=$3
    shift 3
    "$mpirun" -n "$ranks" --oversubscribe --bind-to none "$billow" run "$deck" "$@" \
        --set time.max_steps=20 --set output.progress=never \
        --set output.directory="$name/$ranks" > "$name.$ranks.log" 2>&1 ||
        fail "$name on $ranks ranks: $(tail -5 "$name.$ranks.log")"
}

check_deck() { # NAME DECK ARGS...
    local name=$1
    shift
    for ranks in 1 2 3 4; do
        run_on "$name" "$ranks" "$@"
    done
    local steps
    steps=$(tail -1 "$name/1/diagnostics.csv" | cut -d, -f2)
    [ "$steps" = 20 ] || fail "$name: expected 20 steps on one rank, ran $steps"
    local one
    one=$(last_snapshot "$name/1")
    for ranks in 2 3 4; do
        local many="$name/$ranks/$(basename "$one")"
        h5diff --relative=1e-12 "$one" "$many" /PartType0 /PartType0 > "$name.diff.$ranks" ||
            fail "$name: $ranks ranks differ from one: $(head -20 "$name.diff.$ranks")"
        compare_diagnostics "$name/1/diagnostics.csv" "$name/$ranks/diagnostics.csv"
        # The design promises more than the tolerance: the same bits (see the top).
        h5diff -q "$one" "$many" /PartType0 /PartType0 ||
            fail "$name: $ranks ranks agree within 1e-12 but not bitwise with one rank"
        echo "$name: $ranks ranks checked against one rank"
    done
}

check_deck sod_3d "$root_dir/inputs/sod/sod_3d.yaml" --set scene.initial_conditions.spacing=0.0625 \
    --set hydro.neighbours=64 --set time.step_mode=global
# yt opens a snapshot written by 4 ranks (one file, written collectively).
/usr/bin/python3 "$root_dir/tests/ecosystem/yt_load.py" "$(last_snapshot sod_3d/4)" > yt.log 2>&1 ||
    fail "yt could not read the 4-rank snapshot: $(tail -5 yt.log)"
[ -f sod_3d/1/snapshot_0000.hdf5 ] || fail "sod_3d wrote no first snapshot"
cat > sod_file.yaml << EOF
scene:
  dimension: 3
  periodic: true
  gamma: 1.6666666666666667
  initial_conditions: {file: $PWD/sod_3d/1/snapshot_0000.hdf5}
hydro: {scheme: sph, kernel: wendland_c6, neighbours: 64}
time: {end: 0.2, courant: 0.15, step_mode: global}
EOF
check_deck sod_file sod_file.yaml
check_deck khi_sph "$root_dir/inputs/khi/mcnally_2d.yaml" \
    --set scene.initial_conditions.spacing=0.03125 --set analysis.khi=false
check_deck khi_mfm "$root_dir/inputs/khi/mcnally_2d.yaml" \
    --set scene.initial_conditions.spacing=0.03125 --set analysis.khi=false \
    --set hydro.scheme=mfm --set hydro.kernel=cubic_spline --set hydro.neighbours=20
# Without a list (each pass tests its stencil's candidates again, on the build's positions):
# the same bits on every rank count, and the same as the list's.
check_deck khi_sph_cells "$root_dir/inputs/khi/mcnally_2d.yaml" \
    --set scene.initial_conditions.spacing=0.03125 --set analysis.khi=false \
    --set hydro.neighbour_list=cells
h5diff -q "$(last_snapshot khi_sph/1)" "$(last_snapshot khi_sph_cells/1)" /PartType0 /PartType0 ||
    fail "khi_sph: the run without a list differs from the run with one"
# MFM's flux pass reads the list's skin pairs too (its signal velocity): a Cells row holds the
# same ones as the stored rows.
check_deck khi_mfm_cells "$root_dir/inputs/khi/mcnally_2d.yaml" \
    --set scene.initial_conditions.spacing=0.03125 --set analysis.khi=false \
    --set hydro.scheme=mfm --set hydro.kernel=cubic_spline --set hydro.neighbours=20 \
    --set hydro.neighbour_list=cells
h5diff -q "$(last_snapshot khi_mfm/1)" "$(last_snapshot khi_mfm_cells/1)" /PartType0 /PartType0 ||
    fail "khi_mfm: the run without a list differs from the run with one"
finish
