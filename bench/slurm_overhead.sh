#!/usr/bin/env bash
# What the Slurm executor costs per member against the local one, measured in one run: the same
# study through riserd --executor local and riserd --executor slurm (a single-node Slurm started
# by tests/support/slurm_cluster.sh), both with 2 workers on this machine's 2 cores, alternating,
# ROUNDS times. A study's wall time is from its POST to its last run's end (polled every 0.1 s).
# Prints each round, the medians, and (slurm - local) / runs: the overhead per member.
#   bench/slurm_overhead.sh RISERD RISER SOURCE_DIR [STUDY.json] [ROUNDS]
# STUDY.json defaults to 12 short runs (a bed of 60 particles falling through its floor, 0.1 s).
set -euo pipefail
riserd=$1
riser=$2
source_dir=$3
study_file=${4:-}
rounds=${5:-3}
work=$(mktemp -d /tmp/riser_slurm_overhead.XXXXXX)
daemon=
cleanup() {
  [[ -n $daemon ]] && kill -9 "$daemon" 2>/dev/null || true
  "$source_dir/tests/support/slurm_cluster.sh" stop "$work/slurm" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
export "$("$source_dir/tests/support/slurm_cluster.sh" start "$work/slurm")"

if [[ -z $study_file ]]; then
  study_file=$work/study.json
  cat >"$study_file" <<'JSON'
{"name": "overhead", "base": {"preset": "resting_bed", "overrides": {
  "boundaries": {"bottom": {"kind": "outlet"}},
  "initial_particles": {"random_beds": [{"count": 60,
    "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0.02, "y_max_m": 0.07}}]},
  "time": {"end_s": 0.1}, "diagnostics": {"interval_s": 0.01}}},
  "axes": [{"pointer": "/collisions/particle_particle/restitution", "values": [0.5, 0.7, 0.9]}],
  "seeds": 4}
JSON
fi

# study_wall EXECUTOR: starts riserd, submits the study, prints its wall time in seconds and its
# number of runs.
study_wall() {
  local log=$work/riserd-$1-$RANDOM.log port id start end
  "$riserd" --listen 127.0.0.1:0 --data "$work/data-$1-$RANDOM" --executor "$1" --slurm-riser "$riser" \
    --workers 2 >"$log" 2>&1 &
  daemon=$!
  for _ in $(seq 200); do grep -q listening "$log" && break; sleep 0.05; done
  port=$(sed -n 's|.*listening on http://127.0.0.1:\([0-9]*\).*|\1|p' "$log")
  start=$(date +%s.%N)
  id=$(curl -sS -X POST -H 'Content-Type: application/json' --data @"$study_file" \
    "http://127.0.0.1:$port/api/v1/studies" | jq -r .id)
  for _ in $(seq 36000); do
    curl -sS "http://127.0.0.1:$port/api/v1/studies/$id" | jq -e .terminal >/dev/null && break
    sleep 0.1
  done
  end=$(date +%s.%N)
  runs=$(curl -sS "http://127.0.0.1:$port/api/v1/studies/$id" | jq .run_count)
  state=$(curl -sS "http://127.0.0.1:$port/api/v1/studies/$id" | jq -r .state)
  kill "$daemon"; wait "$daemon" 2>/dev/null || true; daemon=
  [[ $state == succeeded ]] || { echo "slurm_overhead: the $1 study ended $state" >&2; exit 1; }
  awk -v a="$start" -v b="$end" -v n="$runs" 'BEGIN {print b - a, n}'
}

local_times=() slurm_times=()
for round in $(seq "$rounds"); do
  read -r l runs < <(study_wall local)
  read -r s runs < <(study_wall slurm)
  [[ -n ${l:-} && -n ${s:-} ]] || { echo "slurm_overhead: a study failed" >&2; exit 1; }
  local_times+=("$l"); slurm_times+=("$s")
  printf 'round %d: local %.2f s, slurm %.2f s\n' "$round" "$l" "$s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
ml=$(median "${local_times[@]}"); ms=$(median "${slurm_times[@]}")
awk -v n="$runs" -v l="$ml" -v s="$ms" 'BEGIN {
  printf "runs per study: %d; median wall: local %.2f s, slurm %.2f s; ratio %.2f; " \
         "overhead per member %.3f s (2 at a time)\n", n, l, s, s / l, (s - l) / n }'
