#!/usr/bin/env bash
# `riser study` end to end: a study of two members x two seeds runs every run into its own
# directory, two at a time, and writes the summary (each statistic's mean over the seeds with its
# standard error, JSON and CSV); an invalid study is refused before anything runs, naming the
# member and the pointer; bad options are refused with the allowed range.
# Usage: study_test.sh RISER
set -u
riser=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# 300 sand particles draining through an outlet floor: how many of the initial bed have left by
# 0.1 s depends on where the seed put them.
cat >"$work/drain.json" <<'JSON'
{"name": "drain", "description": "a bed draining through its floor, two restitutions",
 "base": {"preset": "resting_bed", "overrides": {
   "boundaries": {"bottom": {"kind": "outlet"}},
   "initial_particles": {"random_beds": [{"count": 300,
     "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0.02, "y_max_m": 0.07}}]},
   "time": {"end_s": 0.12}, "diagnostics": {"interval_s": 0.01}}},
 "axes": [{"pointer": "/collisions/particle_particle/restitution", "values": [0.5, 0.9]}],
 "seeds": 2, "window": {"from_s": 0.02, "to_s": 0.12}}
JSON
"$riser" study "$work/drain.json" --jobs 2 --dir "$work/out" >"$work/stdout" 2>"$work/err" ||
  { fail "the study exited $?"; cat "$work/err"; }
[[ $(grep -c "riser study: \[[1-4]/4\]" "$work/err") -eq 4 ]] || fail "no progress line for each of 4 runs: $(cat "$work/err")"
for m in 0 1; do
  for s in 1 2; do
    [[ -s $work/out/member-$m/seed-$s/results.h5 ]] || fail "no results.h5 for member $m seed $s"
  done
done
/usr/bin/python3 - "$work/out" <<'PY' || fail "summary.json or summary.csv"
import csv, json, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
assert s["study"] == "drain" and s["seeds"] == 2, s
names = [m["name"] for m in s["members"]]
assert names == ["restitution = 0.5", "restitution = 0.9"], names
for m in s["members"]:
    assert m["failed_runs"] == [], m
    assert [r["seed"] for r in m["runs"]] == [1, 2] and all(r["state"] == "succeeded" for r in m["runs"]), m["runs"]
    assert m["window_s"] == [0.02, 0.12], m
    stats = {x["name"]: x for x in m["statistics"]}
    for name in ["particles_in_riser", "solids_outflow_rate", "initial_left_fraction", "left_fraction_sand"]:
        assert name in stats, (name, sorted(stats))
        assert stats[name]["seeds"] == 2 and stats[name]["standard_error"] >= 0, stats[name]
    left = stats["initial_left_fraction"]
    assert 0 < left["mean"] <= 1, left
    assert stats["left_fraction_sand"]["mean"] == left["mean"], "no feed: the same share"
# The seeds place the bed differently, so they disagree somewhere.
assert any(x["standard_error"] > 0 for m in s["members"] for x in m["statistics"]), s
rows = list(csv.DictReader(open(f"{d}/summary.csv")))
assert len(rows) == sum(len(m["statistics"]) for m in s["members"]), len(rows)
assert rows[0]["member"] == "restitution = 0.5" and float(rows[0]["mean"]) == s["members"][0]["statistics"][0]["mean"]
PY

# The study's results.h5: each member's curves as means over the seeds. Invariant: the particles
# per height bin, averaged over the window's records, sum to the window's mean particle count.
/usr/bin/python3 - "$work/out" <<'PY' || fail "results.h5"
import h5py, numpy, sys
f = h5py.File(f"{sys.argv[1]}/results.h5", "r")
assert f.attrs["study"] == "drain" and f.attrs["seeds"] == 2
for name in ["member_0", "member_1"]:
    m = f["members"][name]
    assert m.attrs["runs_succeeded"] == 2 and m.attrs["runs_failed"] == 0
    p, t = m["profiles"], m["time_series"]
    for curve in ["solids_area_fraction", "height_distribution_sand", "vertical_velocity_histogram",
                  "kinetic_energy_histogram"]:
        assert p[curve].attrs["seeds"] == 2 and (p[curve]["standard_error"][()] >= 0).all(), curve
    n = t["particles_in_riser"]
    assert n["mean"][0] == 300 and n["standard_error"][0] == 0, "every seed starts with 300"
    window = (n["axis"][()] >= 0.02) & (n["axis"][()] <= 0.12)
    total = p["height_distribution_sand"]["mean"][()].sum()
    assert abs(total - n["mean"][()][window].mean()) < 1e-9 * 300, (total, n["mean"][()][window].mean())
    assert (p["solids_area_fraction"]["mean"][()] > 0).any()
PY

# Ctrl-C stops the study: the run going on stops with a checkpoint, no other starts, the summary
# is written and the study says how to continue; --resume keeps the runs that succeeded.
sed 's/"end_s": 0.12/"end_s": 2.0/' "$work/drain.json" >"$work/long.json"
"$riser" study "$work/long.json" --dir "$work/long" >"$work/stdout" 2>"$work/err" &
pid=$!
for _ in $(seq 600); do grep -qF "[1/4]" "$work/err" && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
[[ $? -eq 4 ]] || fail "a stopped study did not exit 4: $(cat "$work/err")"
grep -qF -- "--dir $work/long --resume" "$work/err" || fail "no word on how to continue: $(cat "$work/err")"
[[ -s $work/long/summary.json ]] || fail "a stopped study wrote no summary"
"$riser" study "$work/long.json" --dir "$work/long" --resume >"$work/stdout" 2>"$work/err" ||
  fail "the resumed study exited $?: $(cat "$work/err")"
grep -qF "succeeded (earlier)" "$work/err" || fail "--resume ran the finished run again: $(cat "$work/err")"

# The mean curves with their error bands, from the study's results.h5.
"$(dirname "$0")/../../scripts/plot_study.py" "$work/out" "$work/study.png" >"$work/stdout" 2>"$work/err" ||
  { fail "plot_study.py exited $?"; cat "$work/err"; }
[[ $(stat -c %s "$work/study.png" 2>/dev/null || echo 0) -gt 10000 ]] || fail "no plot of the study"

cat >"$work/bad.json" <<'JSON'
{"name": "bad", "base": {"preset": "inelastic"},
 "members": [{"name": "fine", "patch": {}},
             {"name": "negative", "patch": {"collisions": {"particle_particle": {"restitution": -1}}}}]}
JSON
"$riser" study "$work/bad.json" --dir "$work/bad" >"$work/stdout" 2>"$work/err"
[[ $? -eq 2 ]] || fail "an invalid study did not exit 2"
grep -qF '/members/1: member "negative": /collisions/particle_particle/restitution' "$work/err" ||
  fail "the error does not name the member and the pointer: $(cat "$work/err")"
[[ ! -e $work/bad ]] || fail "an invalid study created its directory"
"$riser" study "$work/drain.json" --jobs 0 >"$work/stdout" 2>"$work/err"
[[ $? -eq 1 ]] || fail "--jobs 0 accepted"
grep -qF "[1, 64]" "$work/err" || fail "--jobs error does not give the range"

[[ $failures -eq 0 ]] && echo "study_test: all checks passed"
exit $((failures > 0))
