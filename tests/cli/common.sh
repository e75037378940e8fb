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
