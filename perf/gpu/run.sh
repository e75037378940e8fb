#!/usr/bin/env bash
# \brief billow on one GPU, from a bare machine: builds Kokkos for CUDA and billow with nvcc,
# runs the unit and physics tests on the GPU, checks the GPU against CPU reference runs within
# a round-off tolerance, and prints the benchmark table (SWIFT's scene at its three support
# radii, and the thesis' 3D KHI step).
#
# Usage: perf/gpu/run.sh [STEPS]   (benchmark steps per run, default 8)
# Needs nvcc (CUDA 12 or 13), g++, cmake and a python3 with numpy and h5py. The libraries billow
# links come from the system, or, on a machine that cannot reach a package archive, from the
# Debian 12 packages perf/gpu/prepare put into .gpu-carry/ (with the Kokkos source and the CPU
# references; without .gpu-carry/ the agreement check is skipped and scripts/setup fetches the
# source). Output: the table on stdout, and build-gpu/report/ (or $OUT/, where set) with the log
# lines, gpu_bench.csv and the test logs. Exit status 1 if a test or the agreement failed.
# Environment: BILLOW_JOBS (compile jobs, default all cores), BILLOW_CACHE (Kokkos' build, default
# /tmp/billow-cache), BILLOW_GPU_FLAVOUR=release (every step on the CPU release build instead:
# checks this script on a machine without a GPU).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
steps="${1:-8}"
carry="${BILLOW_GPU_CARRY:-$root/.gpu-carry}"
flavour="${BILLOW_GPU_FLAVOUR:-gpu}"
scratch="$root/build-gpu"
report="${OUT:-$scratch/report}"
export BILLOW_CACHE="${BILLOW_CACHE:-/tmp/billow-cache}"
BILLOW_JOBS="${BILLOW_JOBS:-$(nproc)}"
export BILLOW_JOBS
mkdir -p "$report"
start=$(date +%s)
phase() { echo "gpu: [$(($(date +%s) - start)) s] $*" | tee -a "$report/phases.txt"; }
failed=0

phase "libraries"
if [ -d "$carry/debs" ]; then
    # Only files the machine lacks are added (--skip-old-files): its own libraries, newer than
    # Debian 12's, are never replaced.
    for deb in "$carry"/debs/*.deb; do
        if command -v dpkg-deb >/dev/null; then
            dpkg-deb --fsys-tarfile "$deb"
        else
            ar p "$deb" data.tar.xz | xz -dc
        fi | tar -x --skip-old-files --keep-directory-symlink -C /
    done
    ldconfig
fi
# Debian names the wrappers by MPI flavour and links the plain names at install time
# (update-alternatives), which unpacking does not do: CMake finds MPI and HDF5 by these names.
wrappers=/tmp/billow-gpu-bin
mkdir -p "$wrappers"
for w in mpicc mpicxx mpirun mpiexec h5pcc; do
    if ! command -v "$w" >/dev/null && [ -x "/usr/bin/$w.openmpi" ]; then
        ln -sf "/usr/bin/$w.openmpi" "$wrappers/$w"
    fi
done
export PATH="$wrappers:$PATH"
command -v nvcc >/dev/null || export PATH="${CUDA_HOME:-/usr/local/cuda}/bin:$PATH"
for tool in nvcc g++ cmake mpicc h5pcc; do
    command -v "$tool" >/dev/null || {
        echo "gpu: $tool not found" >&2
        exit 1
    }
done
# The comparer needs numpy and h5py: the GPU image's python3 has them, Debian's /usr/bin/python3
# where python3 on PATH is another interpreter.
python=""
for candidate in python3 /usr/bin/python3; do
    if "$candidate" -c 'import h5py, numpy' 2>/dev/null; then
        python=$candidate
        break
    fi
done
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
# The driver compiles the sm_80 PTX for a newer GPU; loading every module at start-up keeps
# that compile out of the timed step loop (start-up is not timed).
export CUDA_MODULE_LOADING="${CUDA_MODULE_LOADING:-EAGER}"
nvidia-smi -L 2>/dev/null | tee "$report/device.txt" || echo "gpu: nvidia-smi not found" >&2
nvcc --version | tail -2 | tee -a "$report/device.txt"

if [ "$flavour" = gpu ]; then
    phase "Kokkos for CUDA (-j $BILLOW_JOBS)"
    if [ -f "$carry/kokkos-src.tar.xz" ] && [ ! -f "$BILLOW_CACHE/src/kokkos/CMakeLists.txt" ]; then
        mkdir -p "$BILLOW_CACHE/src"
        tar -xJf "$carry/kokkos-src.tar.xz" -C "$BILLOW_CACHE/src"
    fi
    "$root/scripts/cuda-kokkos" >/dev/null
    bin="$root/build-gpu/bin"
else
    bin="$root/build/bin"
fi

phase "billow, its unit and physics tests ($flavour build, -j $BILLOW_JOBS)"
# scripts/build uses all cores; nvcc needs ~2 GB per job, which a GPU node has.
"$root/scripts/build" "$flavour" billow billow_unit_tests billow_physics_tests
if grep -q 'not found' <(ldd "$bin/billow"); then
    echo "gpu: libraries missing at run time:" >&2
    ldd "$bin/billow" | grep 'not found' >&2
    exit 1
fi
"$bin/billow" info | tee "$report/build_info.txt"

# Each test binary on the GPU; a failure is reported and the script goes on to the benchmarks.
where=GPU
[ "$flavour" = gpu ] || where=CPU
for t in billow_unit_tests billow_physics_tests; do
    phase "$t on the $where"
    # In a scratch folder: some tests write their runs into the working directory.
    mkdir -p "$scratch/tests"
    if (cd "$scratch/tests" && "$bin/$t" --gtest_brief=1) >"$report/$t.log" 2>&1; then
        echo "gpu: $t: $(grep -E '^\[  PASSED  \]' "$report/$t.log")"
    else
        failed=1
        echo "gpu: $t FAILED:"
        grep -m 40 -E '^\[  (FAILED|PASSED)  \]|Failure|rror' "$report/$t.log" || true
    fi
done

phase "agreement with the CPU references"
if [ -d "$carry/reference" ]; then
    for ref in "$carry"/reference/*/; do
        name=$(basename "$ref")
        read -r -a args <"$ref/args"
        dir="$scratch/agreement/$name"
        rm -rf "$dir"
        if "$bin/billow" run "${args[@]}" --set output.progress=never \
            --set output.checkpoint_every=0 --set "output.directory=$dir" \
            >"$report/agreement_$name.log" 2>&1; then
            if [ -z "$python" ]; then
                failed=1
                echo "gpu: no python3 with numpy and h5py: agreement of $name not checked"
            elif ! "$python" "$root/perf/gpu/compare.py" "$ref" "$dir" |
                tee -a "$report/agreement.txt"; then
                failed=1
            fi
        else
            failed=1
            echo "gpu: agreement run $name failed:"
            tail -5 "$report/agreement_$name.log"
        fi
    done
else
    echo "gpu: no $carry/reference (perf/gpu/prepare makes it): agreement not checked"
fi

# name | deck | overrides; SWIFT's scene as perf/swift runs it, then the thesis' step.
benchmarks=(
    "swift_sph_wc6_122|inputs/perf/swift_khi_3d.yaml|--set hydro.neighbours=122"
    "swift_sph_wc6_304|inputs/perf/swift_khi_3d.yaml|--set hydro.neighbours=304"
    "swift_mfm_cubic_56|inputs/perf/swift_khi_3d.yaml|--set hydro.scheme=mfm --set hydro.kernel=cubic_spline --set hydro.neighbours=56 --set mfm.riemann=hllc"
    "thesis_khi_3d_sph_wc6_295|inputs/khi/beck_2015_3d.yaml|--set output.snapshot_every=1000"
    "thesis_khi_3d_sph_wc6_295_bits|inputs/khi/beck_2015_3d.yaml|--set output.snapshot_every=1000 --set hydro.neighbour_list=bits"
)
csv="benchmark,particles,steps,step_loop_s,s_per_step,updates,updates_per_s,s_per_full_update,resident_bytes_per_particle"
for entry in "${benchmarks[@]}"; do
    IFS='|' read -r name deck overrides <<<"$entry"
    phase "benchmark $name, $steps steps"
    dir="$scratch/bench/$name"
    # shellcheck disable=SC2086  # the overrides are separate words
    if ! log=$("$bin/billow" run "$root/$deck" $overrides --set "time.max_steps=$steps" \
        --set "output.directory=$dir" --set output.progress=never \
        --set output.checkpoint_every=0 2>&1); then
        failed=1
        echo "gpu: benchmark $name failed:"
        tail -5 <<<"$log"
        continue
    fi
    rm -rf "$dir"
    line=$(grep '^billow: timing:' <<<"$log" || true)
    particles=$(grep -m 1 -oE '[0-9]+ particles' <<<"$log" | cut -d' ' -f1 || true)
    if [ -z "$line" ] || [ -z "$particles" ]; then
        failed=1
        echo "gpu: benchmark $name printed no timing line"
        continue
    fi
    # billow: timing: S s in N steps, U particle updates, R updates/s on ...; memory: B bytes/particle
    read -r seconds nsteps updates rate resident < <(sed -E \
        's/.*timing: ([0-9.e+]+) s in ([0-9]+) steps, ([0-9.e+]+) particle updates, ([0-9.e+]+) updates\/s.*memory: ([0-9]+) bytes.*/\1 \2 \3 \4 \5/' \
        <<<"$line")
    row=$(awk -v n="$particles" -v s="$seconds" -v k="$nsteps" -v u="$updates" -v r="$rate" \
        -v b="$resident" -v name="$name" \
        'BEGIN{printf "%s,%s,%d,%.4g,%.4g,%.6g,%.4g,%.4g,%s", name, n, k, s, s/k, u, r, n/r, b}')
    csv+=$'\n'"$row"
    echo "gpu: $row"
done
printf '%s\n' "$csv" >"$report/gpu_bench.csv"
phase "done"
echo
cat "$report/device.txt"
column -s, -t <"$report/gpu_bench.csv" 2>/dev/null || cat "$report/gpu_bench.csv"
[ -f "$report/agreement.txt" ] && cat "$report/agreement.txt"
exit "$failed"
