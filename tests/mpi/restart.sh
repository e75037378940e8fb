#!/usr/bin/env bash
# \brief Restart files: continuing a run from its checkpoint gives the run that never stopped.
#   1. 40 steps straight against 20 steps, then --restart to 40: the same bits in every particle
#      field, and diagnostics.csv within 1e-12 (its totals sum the particles in memory order,
#      which the restart rebuilds differently), with SPH (block steps, wake-up limiter,
#      Cullen-Dehnen, conduction) and with MFM (whose flux-evaluation counter is state too),
#      each also with the other forms of the neighbour list (SPH bits, MFM cells: rebuilt
#      from the checkpoint's list positions, as the default's);
#   2. the 20-step checkpoint continued on 2 and 3 ranks: particle fields bitwise equal too,
#      diagnostics within 1e-12 (totals summed per rank);
#   3. SIGTERM mid-run: exit 0 with a checkpoint; continued to step k + 10, it equals a run of
#      k + 10 steps straight;
#   4. a truncated restart file and a snapshot given as one: exit code 2 naming the file, and no
#      file of the output directory touched.
# Usage: restart.sh BILLOW MPIRUN
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root_dir/tests/cli/common.sh"
mpirun="$2"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
deck="$root_dir/inputs/khi/mcnally_2d.yaml"
small=(--set scene.initial_conditions.spacing=0.03125 --set analysis.khi=false
       --set output.progress=never)
mfm=(--set hydro.scheme=mfm --set hydro.kernel=cubic_spline --set hydro.neighbours=20)

same_particles() { # A B: the last snapshots' particle fields, bitwise
    local a b
    a=$(last_snapshot "$1")
    b=$(last_snapshot "$2")
    [ "$(basename "$a")" = "$(basename "$b")" ] || fail "$1 ends at $a, $2 at $b"
    h5diff -q "$a" "$b" /PartType0 /PartType0 || fail "$a and $b: particle fields differ"
}

for scheme in sph mfm sph_bits mfm_cells; do
    extra=()
    case "$scheme" in
    mfm) extra=("${mfm[@]}") ;;
    sph_bits) extra=(--set hydro.neighbour_list=bits) ;;
    mfm_cells) extra=("${mfm[@]}" --set hydro.neighbour_list=cells) ;;
    esac
    "$billow" run "$deck" "${small[@]}" "${extra[@]}" --set time.max_steps=40 \
        --set output.directory="$scheme/straight" > "$scheme.straight.log" 2>&1 ||
        fail "$scheme straight run: $(tail -3 "$scheme.straight.log")"
    "$billow" run "$deck" "${small[@]}" "${extra[@]}" --set time.max_steps=20 \
        --set output.directory="$scheme/split" > "$scheme.first.log" 2>&1 ||
        fail "$scheme first half: $(tail -3 "$scheme.first.log")"
    [ -f "$scheme/split/restart.hdf5" ] || fail "$scheme: no restart.hdf5 after max_steps"
    cp "$scheme/split/restart.hdf5" "$scheme/checkpoint_20.hdf5"
    "$billow" run --restart "$scheme/split/restart.hdf5" --set time.max_steps=40 \
        > "$scheme.second.log" 2>&1 || fail "$scheme second half: $(tail -3 "$scheme.second.log")"
    same_particles "$scheme/straight" "$scheme/split"
    # The totals are sums over the particles in memory order, which a restart rebuilds
    # differently: the same to round-off, not bitwise.
    compare_diagnostics "$scheme/straight/diagnostics.csv" "$scheme/split/diagnostics.csv"
    for ranks in 2 3; do
        "$mpirun" -n "$ranks" --oversubscribe --bind-to none "$billow" run \
            --restart "$scheme/checkpoint_20.hdf5" --set time.max_steps=40 \
            --set output.directory="$scheme/ranks_$ranks" > "$scheme.ranks_$ranks.log" 2>&1 ||
            fail "$scheme restart on $ranks ranks: $(tail -3 "$scheme.ranks_$ranks.log")"
        same_particles "$scheme/straight" "$scheme/ranks_$ranks"
        compare_diagnostics "$scheme/straight/diagnostics.csv" "$scheme/ranks_$ranks/diagnostics.csv"
    done
    echo "$scheme: 20 + 20 steps (1, 2 and 3 ranks for the second half) equal 40 straight"
done

# SIGTERM while running: a bigger lattice, so that there is time to send it mid-run.
big=(--set scene.initial_conditions.spacing=0.015625 --set analysis.khi=false
     --set output.progress=always)
"$billow" run "$deck" "${big[@]}" --set time.max_steps=100000 --set output.directory=term \
    > term.log 2>&1 &
pid=$!
# The progress line ("step N  t ...") after every step: wait for the third.
for _ in $(seq 600); do
    [ "$(grep -c '^step ' term.log 2>/dev/null)" -ge 3 ] && break
    sleep 0.1
done
kill -TERM "$pid"
code=0
wait "$pid" || code=$?
[ "$code" = 0 ] || fail "SIGTERM: exit code $code (expected 0): $(tail -3 term.log)"
k=$(sed -n 's/.*stopped by signal 15 at step \([0-9]*\).*/\1/p' term.log)
if [ -z "$k" ]; then
    fail "SIGTERM: no stop message: $(tail -3 term.log)"
else
    "$billow" run --restart term/restart.hdf5 --set time.max_steps=$((k + 10)) \
        --set output.progress=never > term.second.log 2>&1 ||
        fail "SIGTERM restart: $(tail -3 term.second.log)"
    "$billow" run "$deck" "${big[@]}" --set output.progress=never \
        --set time.max_steps=$((k + 10)) --set output.directory=term_straight \
        > term.straight.log 2>&1 || fail "SIGTERM reference: $(tail -3 term.straight.log)"
    same_particles term_straight term
    echo "SIGTERM at step $k, continued to step $((k + 10)): equals the straight run"
fi

# Bad restart files: a clear error, exit code 2, nothing in the output directory touched.
before=$(cd sph/split && ls -l --time-style=+%s.%N && md5sum ./*)
head -c 20000 sph/split/restart.hdf5 > truncated.hdf5
code=0
"$billow" run --restart truncated.hdf5 > bad.log 2>&1 || code=$?
[ "$code" = 2 ] || fail "truncated restart file: exit code $code, expected 2"
grep -q "truncated.hdf5: .*\(truncated\|corrupted\)" bad.log ||
    fail "truncated restart file: unclear message: $(cat bad.log)"
code=0
"$billow" run --restart sph/split/snapshot_0000.hdf5 > notrestart.log 2>&1 || code=$?
[ "$code" = 2 ] || fail "snapshot as restart file: exit code $code, expected 2"
grep -q "snapshot_0000.hdf5: not a restart file" notrestart.log ||
    fail "snapshot as restart file: unclear message: $(cat notrestart.log)"
after=$(cd sph/split && ls -l --time-style=+%s.%N && md5sum ./*)
[ "$before" = "$after" ] || fail "a failed restart changed files in the output directory"
finish
