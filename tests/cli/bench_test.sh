#!/usr/bin/env bash
# `riser bench` end to end: the quick accuracy-cost matrix writes results.json, report.md and
# its plots, with every section and scene; bad options are refused with the allowed values.
# Usage: bench_test.sh RISER
set -u
riser=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$riser" bench --quick --report "$work/report" >"$work/out" 2>"$work/err" || { fail "quick bench exit $?"; cat "$work/err"; }
for file in results.json report.md riser.png scaling.png scene_settling_sand.png scene_lid_driven_cavity.png; do
  [[ -s $work/report/$file ]] || fail "no $file"
done
/usr/bin/python3 - "$work/report" <<'PY' || fail "results.json or report.md"
import json, math, sys
d = sys.argv[1]
r = json.load(open(f"{d}/results.json"))
assert r["quick"] is True
names = [s["name"] for s in r["scenes"]]
assert names == ["settling_sand", "oblique_wall_impact", "granular_gas_cooling", "poiseuille_channel",
                 "lid_driven_cavity", "packed_bed_rising_gas"], names
for s in r["scenes"]:
    for run in s["runs"]:
        assert math.isfinite(run["error"]) and run["error"] >= 0, (s["name"], run)
        assert run["wall_s"] > 0 and run["steps"] > 0, (s["name"], run)
# Poiseuille: the finer grid is the more accurate.
p = r["scenes"][3]["runs"]
assert p[1]["error"] < p[0]["error"], p
riser = r["riser"]
assert len(riser["runs"]) == 2 and all(len(x["samples"]) == 2 for x in riser["runs"])
assert len(riser["height_m"]) == 44
for x in riser["runs"]:
    for s in x["samples"]:
        assert len(s["statistics"]["holdup"]) == 44
        assert s["steps"] == round(riser["end_s"] / x["knobs"]["time.dt_s"])
text = open(f"{d}/report.md").read()
for needle in ["Pareto front", "## The reference riser", "within the scatter", "Fitted exponent", "(riser.png)"]:
    assert needle in text, needle
PY
grep -q "riser bench: wrote" "$work/err" || fail "no progress lines"

"$riser" bench --seeds 1 >"$work/out" 2>"$work/err"
[[ $? -eq 1 ]] || fail "--seeds 1 accepted"
grep -qF "[2, 100]" "$work/err" || fail "--seeds error does not give the range: $(cat "$work/err")"
"$riser" bench --only gas >"$work/out" 2>"$work/err"
[[ $? -eq 1 ]] || fail "--only gas accepted"
grep -qF "scenes, riser or scaling" "$work/err" || fail "--only error does not list the sections"
"$riser" bench --quick --only scenes --scenes no_such_scene --report "$work/none" >"$work/out" 2>"$work/err"
[[ $? -eq 1 ]] || fail "an unknown scene was accepted"
grep -qF "no_such_scene" "$work/err" || fail "the unknown scene is not named"

[[ $failures -eq 0 ]] && echo "bench_test: all checks passed"
exit $((failures > 0))
