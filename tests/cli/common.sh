# \brief Shared helpers of the CLI tests: a scratch directory and assertions with messages.
set -euo pipefail
billow="$1"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/billow-cli.XXXXXX")
trap '[ -n "${BILLOW_KEEP_SCRATCH:-}" ] || rm -rf "$scratch"' EXIT
cd "$scratch"
export OMP_PROC_BIND=false
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures check(s) failed"
        exit 1
    fi
    echo "all checks passed"
}
# Bitwise equality of two run directories: diagnostics.csv and the particle data of
# snapshots 0000-0002.
same_results() {
    cmp -s "$1/diagnostics.csv" "$2/diagnostics.csv" || fail "$1, $2: diagnostics.csv differ"
    for k in 0000 0001 0002; do
        h5diff -q "$1/snapshot_$k.hdf5" "$2/snapshot_$k.hdf5" /PartType0 ||
            fail "$1, $2: snapshot_$k particle data differ"
    done
}
# diagnostics.csv of two runs within 1e-12 of each column's scale (momentum, zero up to
# round-off in the test decks, against sqrt(2 M E_kin)): totals summed over different rank
# counts differ in the last bits.
compare_diagnostics() {
    python3 - "$1" "$2" <<'PY' || fail "$1 and $2 differ beyond 1e-12"
import csv, sys
a = list(csv.reader(open(sys.argv[1])))
b = list(csv.reader(open(sys.argv[2])))
assert a[0] == b[0] and len(a) == len(b), "different rows or columns"
col = {name: [float(r[c]) for r in a[1:]] for c, name in enumerate(a[0])}
# Momentum is zero up to round-off in these decks: measure it against the momentum a flow
# with the run's kinetic energy carries, sqrt(2 M E_kin).
momentum_scale = (2 * max(col["mass"]) * max(col["kinetic"])) ** 0.5
for c, name in enumerate(a[0]):
    x = col[name]
    y = [float(r[c]) for r in b[1:]]
    own = max(abs(v) for v in x)
    scale = max(momentum_scale if name.startswith("momentum") else own, 1e-300)
    worst = max(abs(u - v) for u, v in zip(x, y)) / scale
    if worst > 1e-12:
        sys.exit(f"column {name}: largest difference {worst:.3g} of its scale")
PY
}
# The highest-numbered regular snapshot of a run directory.
last_snapshot() {
    find "$1" -maxdepth 1 -name 'snapshot_[0-9]*.hdf5' | sort | tail -1
}
