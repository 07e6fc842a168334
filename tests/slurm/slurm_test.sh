#!/usr/bin/env bash
# riserd --executor slurm against a real single-node Slurm (tests/support/slurm_cluster.sh starts
# slurmctld and slurmd on this machine), end to end:
#   1. a study of 2 members x 2 seeds runs as 4 Slurm jobs (one per run, each COMPLETED in
#      scontrol), all four handed to Slurm at once by riserd's one worker thread (they wait in
#      Slurm's queue while its partition is down), reports progress and the latest diagnostics,
#      and summarises over its seeds;
#   2. riserd killed with -9 while a job runs, and started again, follows the same job (no second
#      job for the run) to the run's success;
#   3. pause signals the job, which stops with a checkpoint (the run paused), and resume submits
#      a new job that continues from it to success;
#   4. an scancel that riserd did not send fails the run with Slurm's state (CANCELLED).
# Every wait is bounded. Runs as root (Slurm's daemons and the jobs run as root).
#   tests/slurm/slurm_test.sh RISERD RISER SOURCE_DIR
set -euo pipefail
riserd=$1
riser=$2
source_dir=$3
work=$(mktemp -d /tmp/riser_slurm_test.XXXXXX)
cluster=$work/slurm
daemon=
cleanup() {
  [[ -n $daemon ]] && kill -9 "$daemon" 2>/dev/null || true
  "$source_dir/tests/support/slurm_cluster.sh" stop "$cluster" >/dev/null 2>&1 || true
  [[ ${KEEP_WORK:-} ]] || rm -rf "$work"
}
trap cleanup EXIT

fail() { echo "slurm_test: FAIL: $*" >&2; [[ -f $work/riserd.log ]] && tail -n 30 "$work/riserd.log" >&2; exit 1; }
say() { echo "slurm_test: $*"; }

started=$SECONDS
export "$("$source_dir/tests/support/slurm_cluster.sh" start "$cluster")"
say "cluster up in $((SECONDS - started)) s ($SLURM_CONF)"

start_riserd() {
  "$riserd" --listen 127.0.0.1:0 --data "$work/data" --executor slurm --slurm-riser "$riser" \
    --workers 1 >>"$work/riserd.log" 2>&1 &
  daemon=$!
  for _ in $(seq 200); do
    [[ $(grep -c listening "$work/riserd.log" || true) -gt ${1:-0} ]] && break
    sleep 0.05
  done
  port=$(grep listening "$work/riserd.log" | tail -n 1 | sed -n 's|.*listening on http://127.0.0.1:\([0-9]*\).*|\1|p')
  [[ -n $port ]] || fail "riserd did not start"
  base=http://127.0.0.1:$port
}
json=(-H 'Content-Type: application/json')
get() { curl -sS --max-time 10 "$base$1"; }
post() { curl -sS --max-time 10 -X POST "${json[@]}" ${2:+-d "$2"} "$base$1"; }
# wait_for SECONDS COMMAND...: polls every 0.2 s.
wait_for() {
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do ((SECONDS < deadline)) || return 1; sleep 0.2; done
}
run_state() { get "/api/v1/runs/$1" | jq -r .state; }
run_is() { [[ $(run_state "$1") == "$2" ]]; }
run_stepped() { [[ $(get "/api/v1/runs/$1" | jq -r .progress.steps) -gt 0 ]]; }
job_of() { grep -o "$1 is Slurm job [0-9]*" "$work/riserd.log" | awk '{print $NF}' | sort -u; }
jobs_named() { scontrol --oneliner show job 2>/dev/null | grep -c "JobName=riser-$1 " || true; }

start_riserd 0

# 1. A study: each run a job, all handed over at once and waiting in Slurm's queue.
scontrol update PartitionName=riser State=DOWN
study='{"name": "drain", "base": {"preset": "resting_bed", "overrides": {
  "boundaries": {"bottom": {"kind": "outlet"}},
  "initial_particles": {"random_beds": [{"count": 60,
    "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0.02, "y_max_m": 0.07}}]},
  "time": {"end_s": 0.1}, "diagnostics": {"interval_s": 0.01}}},
  "axes": [{"pointer": "/collisions/particle_particle/restitution", "values": [0.5, 0.9]}],
  "seeds": 2, "window": {"from_s": 0.0, "to_s": 0.1}}'
id=$(post /api/v1/studies "$study" | jq -r .id)
[[ $id == study-* ]] || fail "the study was not accepted"
jobs_pending() { [[ $(squeue -h -t PENDING -o %j | grep -c '^riser-run-' || true) -ge 4 ]]; }
wait_for 30 jobs_pending ||
  fail "riserd's one worker handed $(squeue -h -t PENDING -o %j | grep -c '^riser-run-' || true) of the 4 runs to Slurm"
scontrol update PartitionName=riser State=UP
study_done() { get "/api/v1/studies/$id" | jq -e .terminal >/dev/null; }
wait_for 240 study_done || fail "the study did not end within 240 s"
body=$(get "/api/v1/studies/$id")
[[ $(jq -r .state <<<"$body") == succeeded ]] || fail "study: $(jq -c '{state, counts}' <<<"$body")"
for run in $(jq -r '.members[].runs[].run' <<<"$body"); do
  job=$(job_of "$run")
  [[ -n $job ]] || fail "$run ran as no Slurm job"
  scontrol --oneliner show job "$job" | grep -q "JobState=COMPLETED" || fail "job $job of $run did not complete"
  [[ -f $work/data/runs/$run/slurm.out ]] || fail "$run has no slurm.out"
  [[ $(get "/api/v1/runs/$run" | jq -r .progress.steps) -gt 0 ]] || fail "$run reported no progress"
  [[ $(get "/api/v1/runs/$run" | jq -r .diagnostics.particles_in_riser) != null ]] ||
    fail "$run has no latest diagnostics"
done
summary=$(get "/api/v1/studies/$id/summary")
[[ $(jq '[.members[].statistics[] | select(.name == "particles_in_riser") | .seeds] | min' <<<"$summary") == 2 ]] ||
  fail "the summary does not cover both seeds: $summary"
say "1. a study of 4 runs as 4 Slurm jobs, handed over at once by one worker: passed ($((SECONDS - started)) s)"

# The gas of the empty riser: a cost per step that stays the same, about 15 s of wall time here.
long='{"preset": "empty_riser", "overrides": {"time": {"end_s": 0.15},
  "output": {"checkpoint_interval_s": 0.01, "snapshot_interval_s": 0.02}}}'

# 2. kill -9 and a restart: the same job is followed to the end.
run=$(post /api/v1/runs "$long" | jq -r .id)
wait_for 120 run_stepped "$run" || fail "$run did not start"
job=$(job_of "$run")
kill -9 "$daemon"
wait "$daemon" 2>/dev/null || true
squeue -h -j "$job" -o %T | grep -q RUNNING || fail "job $job did not outlive riserd"
start_riserd 1
wait_for 240 run_is "$run" succeeded || fail "$run after the restart: $(run_state "$run")"
[[ $(job_of "$run") == "$job" ]] || fail "$run was given another job: $(job_of "$run" | tr '\n' ' ')"
[[ $(jobs_named "$run") == 1 ]] || fail "$run ran in $(jobs_named "$run") jobs"
say "2. kill -9 and restart followed job $job to success: passed ($((SECONDS - started)) s)"

# 3. Pause stops the job with a checkpoint; resume continues in a new job.
run=$(post /api/v1/runs "$long" | jq -r .id)
wait_for 120 run_stepped "$run" || fail "$run did not start"
first=$(job_of "$run")
post "/api/v1/runs/$run/pause" >/dev/null
wait_for 60 run_is "$run" paused || fail "$run did not pause: $(run_state "$run")"
[[ -f $work/data/runs/$run/checkpoint.bin ]] || fail "$run paused without a checkpoint"
paused_at=$(get "/api/v1/runs/$run" | jq -r .progress.steps)
post "/api/v1/runs/$run/resume" >/dev/null
wait_for 240 run_is "$run" succeeded || fail "$run after resume: $(run_state "$run")"
[[ $(job_of "$run" | wc -l) == 2 ]] || fail "$run did not run in a second job"
grep -q "resume" "$work/data/runs/$run/job.sh" || fail "the second job did not resume"
say "3. pause at step $paused_at (job $first) and resume in a new job: passed ($((SECONDS - started)) s)"

# 4. An scancel riserd did not send fails the run with Slurm's word.
run=$(post /api/v1/runs "$long" | jq -r .id)
wait_for 120 run_stepped "$run" || fail "$run did not start"
scancel "$(job_of "$run")"
wait_for 60 run_is "$run" failed || fail "$run after scancel: $(run_state "$run")"
reason=$(get "/api/v1/runs/$run" | jq -r .reason)
[[ $reason == *CANCELLED* ]] || fail "the reason does not give Slurm's state: $reason"
say "4. an outside scancel failed the run: \"$reason\": passed ($((SECONDS - started)) s)"
say "all checks passed"
