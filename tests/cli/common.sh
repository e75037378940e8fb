# \brief Shared helpers of the CLI tests: a scratch directory and assertions with messages.
set -euo pipefail
billow="$1"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/billow-cli.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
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
