#!/usr/bin/env bash
# The README's and docs/api.md's curl examples, run against a real riserd on a free loopback port:
# each request is the documented one (only the host, port, run ids and end times differ), and
# each answer is checked for its status and the members the documentation shows.
#   tests/scripts/api_walkthrough.sh RISERD SOURCE_DIR
set -euo pipefail
riserd=$1
source_dir=$2
work=$(mktemp -d)
trap 'kill -9 "$daemon" 2>/dev/null || true; rm -rf "$work"' EXIT

fail() { echo "api_walkthrough: FAIL: $*" >&2; exit 1; }
expect_status() {  # expect_status WANT CURL-ARGS...: runs curl, checks the status, body in $body
  local want=$1; shift
  local code
  code=$(curl -sS -o "$work/body" -w '%{http_code}' "$@")
  body=$(cat "$work/body")
  [[ $code == "$want" ]] || fail "$* answered $code, expected $want: $body"
}

"$riserd" --listen 127.0.0.1:0 --data "$work/data" --workers 1 >"$work/out" 2>&1 &
daemon=$!
for _ in $(seq 100); do grep -q listening "$work/out" && break; sleep 0.05; done
port=$(sed -n 's|.*listening on http://127.0.0.1:\([0-9]*\).*|\1|p' "$work/out")
[[ -n $port ]] || fail "riserd did not start: $(cat "$work/out")"
base=http://127.0.0.1:$port
json=(-H 'Content-Type: application/json')

# Submit a preset with overrides; the answer echoes the resolved case.
expect_status 201 -X POST "${json[@]}" \
  -d '{"preset":"inelastic","overrides":{"time":{"end_s":0.005}}}' "$base/api/v1/runs"
id=$(jq -r .id <<<"$body")
[[ $(jq -r .case.time.end_s <<<"$body") == 0.005 ]] || fail "the override is not echoed"
[[ $(jq -r .case.time.dt_s <<<"$body") == 5e-05 ]] || fail "the default dt is not resolved"

# Poll until terminal, as docs/api.md does.
until curl -sS "$base/api/v1/runs/$id" | jq -e .terminal >/dev/null; do sleep 0.2; done
expect_status 200 "$base/api/v1/runs/$id"
[[ $(jq -r .state <<<"$body") == succeeded ]] || fail "run $id: $(jq -r .state <<<"$body")"
[[ $(jq -r .progress.steps <<<"$body") == 100 ]] || fail "run $id did not take 100 steps"

# A full case file wrapped in {"case": ...}.
jq '.time.end_s = 0.002 | {case: .}' "$source_dir/configs/paper/inelastic.json" |
  curl -sS -o "$work/body" -X POST "${json[@]}" -d @- "$base/api/v1/runs"
full=$(jq -r .id "$work/body")
[[ $full == run-* ]] || fail "a full case was not accepted: $(cat "$work/body")"

# Listing, filter and pagination.
expect_status 200 "$base/api/v1/runs?state=succeeded,running,queued&limit=1"
[[ $(jq '.runs | length' <<<"$body") == 1 ]] || fail "limit=1 gave another count"
next=$(jq -r .next_page_token <<<"$body")
expect_status 200 "$base/api/v1/runs?limit=50&page_token=$next"
[[ $(jq -r '.runs[0].id' <<<"$body") == "$full" ]] || fail "the second page does not follow"

# Series as JSON and as CSV.
expect_status 200 "$base/api/v1/runs/$id/series?columns=particles_in_riser,pressure_drop&since=0.002"
[[ $(jq '.columns | length' <<<"$body") == 3 ]] || fail "columns filter"
[[ $(jq '.columns[0].values | length' <<<"$body") == 3 ]] || fail "since filter: $body"
curl -sS -o "$work/series.csv" "$base/api/v1/runs/$id/series?format=csv"
head -1 "$work/series.csv" | grep -q '^time_s,particles_in_riser\[1\]' || fail "CSV header"
[[ $(wc -l <"$work/series.csv") == 7 ]] || fail "CSV records: $(wc -l <"$work/series.csv")"

# Results and snapshots, opened with h5py.
(cd "$work" && curl -sS -OJ "$base/api/v1/runs/$id/results.h5")
[[ -f $work/$id-results.h5 ]] || fail "results.h5 was not saved as $id-results.h5"
# The browser's part of results.h5: the steady state of a 5 ms run is "not stationary", and the
# steady mean of Gs is left out where the run has none.
expect_status 200 "$base/api/v1/runs/$id/results.json"
[[ $(jq -r '.groups["/steady"].stationary' <<<"$body") == no ]] || fail "results.json: $body"
[[ $(jq '.groups["/steady/solids_circulation_rate"].samples' <<<"$body") != null ]] ||
  fail "results.json has no steady state of Gs: $body"
[[ $(jq '.groups["/steady/solids_circulation_rate"] | {mean, standard_error} | .mean' <<<"$body") == null ]] ||
  fail "a steady mean of a run that is not stationary: $body"
expect_status 200 "$base/api/v1/runs/$id/snapshots"
snapshot=$(jq -r '.snapshots[-1].name' <<<"$body")
(cd "$work" && curl -sS -O "$base/api/v1/runs/$id/snapshots/$snapshot")
/usr/bin/python3 - "$work/$id-results.h5" "$work/$snapshot" <<'PY' || fail "h5py cannot read the downloads"
import json, sys, h5py
with h5py.File(sys.argv[1], "r") as results:
    assert json.loads(results.attrs["case"])["time"]["end_s"] == 0.005
with h5py.File(sys.argv[2], "r") as snapshot:
    assert snapshot.attrs["step"] == 100, snapshot.attrs["step"]
PY

# Pause, resume, cancel, delete.
expect_status 201 -X POST "${json[@]}" \
  -d '{"preset":"inelastic","overrides":{"time":{"end_s":1.0}}}' "$base/api/v1/runs"
long=$(jq -r .id <<<"$body")
until [[ $(curl -sS "$base/api/v1/runs/$long" | jq -r .state) == running ]]; do sleep 0.1; done
expect_status 202 -X POST "$base/api/v1/runs/$long/pause"
until [[ $(curl -sS "$base/api/v1/runs/$long" | jq -r .state) == paused ]]; do sleep 0.1; done
expect_status 202 -X POST "$base/api/v1/runs/$long/resume"
expect_status 202 -X POST "$base/api/v1/runs/$long/cancel"
until curl -sS "$base/api/v1/runs/$long" | jq -e .terminal >/dev/null; do sleep 0.1; done
expect_status 409 -X POST "$base/api/v1/runs/$long/resume"
expect_status 204 -X DELETE "$base/api/v1/runs/$long"
expect_status 404 "$base/api/v1/runs/$long"

# The error example: a problem naming the field.
expect_status 422 -X POST "${json[@]}" \
  -d '{"preset":"inelastic","overrides":{"time":{"end_s":-1}}}' "$base/api/v1/runs"
[[ $(jq -r '.errors[0].pointer' <<<"$body") == /overrides/time/end_s ]] || fail "pointer: $body"
[[ $(jq -r .status <<<"$body") == 422 ]] || fail "problem status"

# Idempotency: the retry answers the original run.
key=(-H 'Idempotency-Key: sweep-u72-d05')
expect_status 201 -X POST "${json[@]}" "${key[@]}" \
  -d '{"preset":"inelastic","overrides":{"time":{"end_s":0.001}}}' "$base/api/v1/runs"
first=$(jq -r .id <<<"$body")
headers=$(curl -sS -D - -o /dev/null -X POST "${json[@]}" "${key[@]}" \
  -d '{"preset":"inelastic","overrides":{"time":{"end_s":0.001}}}' "$base/api/v1/runs")
grep -qi "^location: /api/v1/runs/$first" <<<"$headers" || fail "the retry made another run"
grep -qi '^idempotent-replayed: true' <<<"$headers" || fail "no Idempotent-Replayed"

# Presets, schema, OpenAPI, health and metrics.
expect_status 200 "$base/api/v1/presets"
jq -e '.presets[] | select(.name == "inelastic")' <<<"$body" >/dev/null || fail "presets"
expect_status 200 "$base/api/v1/presets/inelastic"
[[ $(jq -r .name <<<"$body") == inelastic ]] || fail "preset document"
expect_status 200 "$base/api/v1/schema"
jq -e '.properties.time' <<<"$body" >/dev/null || fail "schema"
expect_status 200 "$base/api/v1/openapi.json"
[[ $(jq -r .openapi <<<"$body") == 3.1* ]] || fail "openapi version"
expect_status 200 "$base/healthz"
[[ $(jq -r .status <<<"$body") == ok ]] || fail "healthz"
expect_status 200 "$base/metrics"
grep -q '^riser_runs{state="succeeded"}' <<<"$body" || fail "metrics"

# SIGTERM: a clean exit.
kill -TERM "$daemon"
wait "$daemon" || fail "riserd exited with $? on SIGTERM"
grep -q stopped "$work/out" || fail "no shutdown message"
echo "api_walkthrough: all documented examples answered as documented"
