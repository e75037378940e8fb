#!/usr/bin/env bash
# \brief Bad input: exit code 2, a message naming file, line, key and expectation, and nothing
# written (no output directory).
source "$(dirname "$0")/common.sh"

good() {
    cat <<YAML
scene:
  dimension: 2
  box: [2.0, 2.0]
  initial_conditions: {generator: lattice, spacing: 0.125}
hydro: {kernel: cubic_spline, neighbours: 20}
time: {end: 0.1}
output: {directory: out_$1}
YAML
}

# expect_error NAME FRAGMENT... : the deck NAME.yaml fails with exit 2, stderr holds each
# FRAGMENT, and out_NAME does not exist.
expect_error() {
    local name="$1"; shift
    set +e
    "$billow" run "$name.yaml" >stdout.txt 2>stderr.txt
    local code=$?
    set -e
    [ "$code" -eq 2 ] || fail "$name: exit code $code, expected 2 ($(cat stderr.txt))"
    for fragment in "$@"; do
        grep -qF -- "$fragment" stderr.txt || fail "$name: message lacks '$fragment': $(cat stderr.txt)"
    done
    [ ! -e "out_$name" ] || fail "$name: created its output directory"
}

# expect_ic_error NAME FILE FRAGMENT...: the good deck reading initial conditions from FILE fails.
expect_ic_error() {
    local name="$1" file="$2"; shift 2
    good "$name" | sed "s/{generator: lattice, spacing: 0.125}/{file: $file}/" > "$name.yaml"
    expect_error "$name" "$file" "$@"
}

good unknown_key | sed 's/^hydro: {/hydro: {kernal: x, /' > unknown_key.yaml
expect_error unknown_key "unknown_key.yaml:5:" "hydro.kernal" "allowed here"

good wrong_type | sed 's/neighbours: 20/neighbours: lots/' > wrong_type.yaml
expect_error wrong_type "wrong_type.yaml:5:" "hydro.neighbours" "expected a number"

good out_of_range | sed 's/dimension: 2/dimension: 5/' > out_of_range.yaml
expect_error out_of_range "out_of_range.yaml:2:" "scene.dimension" "1, 2 or 3"

good bad_spacing | sed 's/spacing: 0.125/spacing: 0.3/' > bad_spacing.yaml
expect_error bad_spacing "bad_spacing.yaml" "scene.initial_conditions.spacing" "divides"

expect_ic_error missing_ic nowhere.hdf5 "missing or not an HDF5 file"

good too_wide | sed 's/neighbours: 20/neighbours: 2000/' > too_wide.yaml
expect_error too_wide "too_wide.yaml" "exceeds the periodic box length" "hydro.neighbours"

# MFM's options are checked like any other; the exact-solver variant exists for two kernels.
good mfm_limiter | sed 's/^time: {end: 0.1}/mfm: {limiter: minmod}\ntime: {end: 0.1}/' > mfm_limiter.yaml
expect_error mfm_limiter "mfm_limiter.yaml" "mfm.limiter" "springel" "gizmo"
good mfm_exact | sed 's/^hydro: {/hydro: {scheme: mfm, /; s/kernel: [a-z_0-9]*/kernel: quintic_spline/; s/^time: {end: 0.1}/mfm: {riemann: exact}\ntime: {end: 0.1}/' > mfm_exact.yaml
expect_error mfm_exact "mfm_exact.yaml" "no mfm+exact scheme with kernel quintic_spline"
good visc_mode | sed 's/^time: {end: 0.1}/physical_viscosity: {mode: spitzer}\ntime: {end: 0.1}/' > visc_mode.yaml
expect_error visc_mode "visc_mode.yaml" "physical_viscosity.mode" "braginskii" "constant"
good visc_eta | sed 's/^time: {end: 0.1}/physical_viscosity: {mode: constant}\ntime: {end: 0.1}/' > visc_eta.yaml
expect_error visc_eta "visc_eta.yaml" "physical_viscosity.shear_viscosity"
good visc_fraction | sed 's/^time: {end: 0.1}/physical_viscosity: {mode: braginskii, shear_fraction: -1}\ntime: {end: 0.1}/' > visc_fraction.yaml
expect_error visc_fraction "visc_fraction.yaml" "physical_viscosity.shear_fraction" ">= 0"
good visc_kernel | sed 's/kernel: cubic_spline/kernel: wendland_c2/; s/^time: {end: 0.1}/physical_viscosity: {mode: constant, shear_viscosity: 1.0}\ntime: {end: 0.1}/' > visc_kernel.yaml
expect_error visc_kernel "visc_kernel.yaml" "no sph+conduction+viscosity scheme with kernel wendland_c2"
good units_mu | sed 's/^time: {end: 0.1}/units: {mean_molecular_weight: 0}\ntime: {end: 0.1}/' > units_mu.yaml
expect_error units_mu "units_mu.yaml" "units.mean_molecular_weight" "positive"
good analysis_bins | sed 's/^time: {end: 0.1}/analysis: {khi: true, height_bins: 1}\ntime: {end: 0.1}/' > analysis_bins.yaml
expect_error analysis_bins "analysis_bins.yaml" "analysis.height_bins" "[2, 100000]"
good khi_layers | sed 's/dimension: 2/dimension: 2\n  gamma: 1.6666666666666667/; s/{generator: lattice, spacing: 0.125}/{generator: kelvin_helmholtz, spacing: 0.125, dense: {density: 2.0, pressure: 1.0}, light: {density: 1.0, pressure: 2.0}}/' > khi_layers.yaml
expect_error khi_layers "khi_layers.yaml" "scene.initial_conditions.dense" "pressure equilibrium"

good duplicate | sed 's/^time: {end: 0.1}/time: {end: 0.1, end: 0.2}/' > duplicate.yaml
expect_error duplicate "duplicate.yaml:6:" "time.end' appears twice"

good override > override.yaml
set +e
"$billow" run override.yaml --set time.courant=2 >/dev/null 2>stderr.txt; code=$?
set -e
[ "$code" -eq 2 ] || fail "bad --set value: exit $code"
grep -qF -- "--set time.courant" stderr.txt || fail "bad --set value not named: $(cat stderr.txt)"

# IC files with a wrong shape and with a NaN, written by h5py as a user's script would.
/usr/bin/python3 - <<'PY'
import h5py, numpy as np
def write(path, coords, masses):
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        h.attrs["BoxSize"] = 2.0
        h.attrs["NumPart_Total"] = np.array([len(masses), 0, 0, 0, 0, 0], dtype=np.uint32)
        g = f.create_group("PartType0")
        g["Coordinates"] = coords
        g["Masses"] = masses
        g["InternalEnergy"] = np.ones(len(masses))
n = 16
write("shape.hdf5", np.zeros((n, 2)), np.ones(n))
m = np.ones(n); m[3] = np.nan
pos = np.random.default_rng(1).uniform(0, 2, (n, 3)) * [1, 1, 0]
write("nan.hdf5", pos, m)
write("badbox.hdf5", pos, np.ones(n))
with h5py.File("badbox.hdf5", "a") as f:
    f["Header"].attrs["BoxSize"] = -2.0
write("dupid.hdf5", pos, np.ones(n))
with h5py.File("dupid.hdf5", "a") as f:
    f["PartType0/ParticleIDs"] = np.array([1] * 2 + list(range(3, n + 1)), dtype=np.uint64)
PY
expect_ic_error bad_shape shape.hdf5 "Coordinates has shape 16 x 2, expected N x 3"
expect_ic_error nan_ic nan.hdf5 "Masses of particle 3"
expect_ic_error bad_box badbox.hdf5 "BoxSize" "expected positive lengths"
expect_ic_error dup_ids dupid.hdf5 "ParticleIDs are not unique"

set +e
"$billow" run good.yaml --set >/dev/null 2>stderr.txt; code=$?
set -e
[ "$code" -eq 2 ] || fail "--set without a value: exit $code"
"$billow" frobnicate >/dev/null 2>stderr.txt && fail "unknown command accepted"
grep -qF "unknown command 'frobnicate'" stderr.txt || fail "unknown command message: $(cat stderr.txt)"

# `check` validates without writing anything.
good checked > checked.yaml
"$billow" check checked.yaml > check.txt || fail "check rejected a valid deck"
grep -qF "valid" check.txt || fail "check output: $(cat check.txt)"
grep -qF "courant: 0.15" check.txt || fail "check did not print resolved defaults"
[ ! -e out_checked ] || fail "check created the output directory"
finish
