#!/usr/bin/env bash
# The riser command line end to end: exit codes, error output with JSON pointers, the schema,
# presets, limits and overrides, and every command's --help. Usage: riser_cli_test.sh RISER SOURCE_DIR
set -u
riser=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

check() {  # check LABEL EXPECTED_STATUS COMMAND... ; output in $work/out, $work/err
  local label=$1 expected=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local status=$?
  if [[ $status -ne $expected ]]; then
    echo "FAIL: $label: exit $status, expected $expected"; cat "$work/err"; failures=$((failures + 1))
  fi
}
contains() {  # contains LABEL FILE TEXT
  if ! grep -qF -- "$3" "$2"; then
    echo "FAIL: $1: '$3' not in:"; cat "$2"; failures=$((failures + 1))
  fi
}

for command in run validate resolve bench study schema presets; do
  check "riser $command --help" 0 "$riser" "$command" --help
  contains "riser $command --help gives its usage" "$work/out" "usage: riser $command"
done
check "riser run -h, after other arguments" 0 "$riser" run preset:inelastic -h
contains "riser run -h says what CASE is" "$work/out" "CASE is a path"
check "an unknown command with --help is a usage error" 1 "$riser" nonesuch --help

check "every preset validates" 0 "$riser" validate "$source_dir"/configs/paper/*.json "$source_dir"/configs/operation/*.json "$source_dir"/configs/verify/*.json
contains "valid is reported" "$work/out" "configs/paper/inelastic.json: valid"

cat >"$work/bad.json" <<'JSON'
{"domain": {"width_m": -0.07, "height_m": 0.378}, "gas": null,
 "species": [{"name": "sand", "diameter_m": 7e-4, "density_kg_m3": 2650}],
 "collisions": {"particle_particle": {"restitution": 1.2}}, "time": {"end_s": 1, "dt_s": NaN}}
JSON
check "a bad case exits 2" 2 "$riser" validate "$work/bad.json"
contains "width error" "$work/err" "bad.json: /domain/width_m: -0.07 is out of range; allowed: [0.0001, 100] m"
contains "restitution error" "$work/err" "/collisions/particle_particle/restitution"
contains "NaN error" "$work/err" "/time/dt_s: expected a number (0, 1] s, got a non-finite number (NaN)"
contains "error count" "$work/err" "bad.json: 3 errors"

check "one bad among good exits 2" 2 "$riser" validate preset:inelastic "$work/bad.json"
contains "the good one is still reported" "$work/out" "preset:inelastic: valid"

check "a missing file exits 2" 2 "$riser" validate "$work/missing.json"
contains "missing file" "$work/err" "cannot open the file"
check "an unknown preset exits 2" 2 "$riser" validate preset:nonesuch
contains "unknown preset" "$work/err" "no preset named \"nonesuch\""

check "limits are options" 2 "$riser" validate --max-cells 100 preset:inelastic
contains "cell limit" "$work/err" "/gas/grid: 968 cells (nx * ny) exceed the limit; allowed: at most 100"
check "a bad limit is a usage error" 1 "$riser" validate --max-cells -5 preset:inelastic

check "schema prints" 0 "$riser" schema
if ! cmp -s "$work/out" "$source_dir/configs/case.schema.json"; then
  echo "FAIL: riser schema differs from configs/case.schema.json"; failures=$((failures + 1))
fi

check "presets list" 0 "$riser" presets
count=$(($(wc -l <"$work/out") - 1))
files=$(ls "$source_dir"/configs/paper/*.json "$source_dir"/configs/operation/*.json "$source_dir"/configs/verify/*.json | wc -l)
[[ $count -eq $files ]] || { echo "FAIL: riser presets lists $count, configs/ holds $files"; failures=$((failures + 1)); }
contains "reference case listed" "$work/out" "inelastic"

check "resolve with an override" 0 "$riser" resolve preset:inelastic --set '{"time": {"end_s": 0.25}}'
contains "override applied" "$work/out" '"end_s": 0.25'
contains "defaults filled" "$work/out" '"max_simple_iterations": 50'
cp "$work/out" "$work/resolved.json"
check "resolved output validates" 0 "$riser" validate "$work/resolved.json"
check "a bad override exits 2" 2 "$riser" resolve preset:inelastic --set '{"time": {"end_s": -1}}'
contains "override error" "$work/err" "/time/end_s"

short_run='{"time": {"end_s": 0.002}, "output": {"snapshot_interval_s": 0.001, "checkpoint_interval_s": 0.001}}'
check "a short run succeeds" 0 "$riser" run preset:inelastic --set "$short_run" --dir "$work/run" \
  --out "$work/short.h5"
contains "run summary" "$work/err" "riser run: inelastic  succeeded"
contains "stage shares" "$work/err" "stages: forces"
for file in gas.xdmf particles.xdmf series.csv checkpoint.bin snapshots/snap_000002.h5; do
  [[ -f "$work/run/$file" ]] || { echo "FAIL: riser run wrote no $file"; failures=$((failures + 1)); }
done
cp "$work/short.h5" "$work/run/results.h5"
if ! /usr/bin/python3 "$source_dir/tests/output/check_output.py" --run-dir "$work/run" >"$work/out" 2>&1; then
  echo "FAIL: h5py check of the run:"; cat "$work/out"; failures=$((failures + 1))
fi
check "the same run on two threads succeeds" 0 "$riser" run preset:inelastic --set "$short_run" \
  --dir "$work/run2" --threads 2 --quiet
# Every dataset of the results alike, bit for bit (the attributes hold wall times).
if ! /usr/bin/python3 - "$work/short.h5" "$work/run2/results.h5" >"$work/out" 2>&1 <<'PY'
import sys, h5py, numpy as np
one, two = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
names = []
one.visititems(lambda name, item: names.append(name) if isinstance(item, h5py.Dataset) else None)
differ = [n for n in names if not np.array_equal(np.asarray(one[n][()]), np.asarray(two[n][()]))]
assert names and not differ, f"{len(differ)} of {len(names)} datasets differ: {differ[:5]}"
PY
then
  echo "FAIL: two threads made other results than one:"; cat "$work/out"; failures=$((failures + 1))
fi
check "threads out of range are a usage error" 1 "$riser" run preset:inelastic --threads 0
contains "threads error names the range" "$work/err" "--threads 0: expected an integer in [1, 64]"
check "a bad run case exits 2 before running" 2 "$riser" run preset:inelastic --set '{"time": {"dt_s": 0}}' \
  --dir "$work/bad"
contains "run error names the field" "$work/err" "/time/dt_s"
[[ ! -e "$work/bad" ]] || { echo "FAIL: an invalid case created its run directory"; failures=$((failures + 1)); }
# A run killed with SIGKILL keeps every snapshot it finished, readable through its XDMF index,
# and --resume finishes it from the last checkpoint.
kill_run='{"time": {"end_s": 0.02}, "output": {"snapshot_interval_s": 0.001, "checkpoint_interval_s": 0.001}}'
"$riser" run preset:inelastic --set "$kill_run" --dir "$work/killed" --quiet >/dev/null 2>&1 &
pid=$!
# Wait until the index names three snapshots: a snapshot is published before the index that
# names it, so counting the files alone could kill the run between the two.
for _ in $(seq 1 300); do
  [[ $(grep -o 'snap_[0-9]*\.h5' "$work/killed/particles.xdmf" 2>/dev/null | sort -u | wc -l) -ge 3 ]] && break
  sleep 0.1
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
[[ ! -e "$work/killed/results.h5" ]] || { echo "FAIL: the run ended before it was killed"; failures=$((failures + 1)); }
if ! /usr/bin/python3 - "$work/killed" <<'PY'
import pathlib, sys, xml.etree.ElementTree as ET
import h5py
run = pathlib.Path(sys.argv[1])
files = {item.text.strip().split(":")[0] for item in ET.parse(run / "particles.xdmf").iter("DataItem")
         if item.get("Format") == "HDF"}
assert len(files) >= 3, files
for name in files:
    with h5py.File(run / name, "r") as f:
        assert f["particles/position"].shape[1] == 2
PY
then
  echo "FAIL: the killed run's XDMF index names a snapshot that does not open"; failures=$((failures + 1))
fi
check "a killed run resumes" 0 "$riser" run preset:inelastic --set "$kill_run" --dir "$work/killed" --resume
if ! /usr/bin/python3 "$source_dir/tests/output/check_output.py" --run-dir "$work/killed" >"$work/out" 2>&1; then
  echo "FAIL: h5py check of the resumed run:"; cat "$work/out"; failures=$((failures + 1))
fi
check "a run needs one case" 1 "$riser" run
check "resume needs a checkpoint" 1 "$riser" run preset:inelastic --dir "$work/none" --resume
contains "resume message" "$work/err" "no checkpoint.bin"

check "unknown command" 1 "$riser" frobnicate
check "no arguments" 1 "$riser"

if [[ $failures -ne 0 ]]; then
  echo "$failures CLI checks failed"
  exit 1
fi
echo "all CLI checks passed"
