#!/usr/bin/env bash
# The container, built and run (label container): docker/Dockerfile built with Debian's podman on
# a base image made from Debian's archive (docker/base_image.sh), started with a token, waited
# for on /readyz, sent a short run with its token (and one without, refused), results.h5
# downloaded and opened with h5py; then a longer run stopped with SIGTERM, whose checkpoint must
# be in the volume and which the next start must resume. The release build inside the image is a
# clean one, and must print no warning. Prints the image's size, the build time and the
# start-to-ready time.
#   tests/container/container_test.sh SOURCE_DIR
# podman runs with runc and explicit limits: the default crun cannot set RLIMIT_NOFILE here.
set -euo pipefail
source_dir=$1
image=localhost/riserd:test
name=riserd-test-$$
volume=riserd-test-data-$$
token=container-test-token
podman_run=(podman --runtime runc)
limits=(--ulimit nofile=4096:4096 --ulimit nproc=4096:4096)

fail() { echo "container_test: FAIL: $*" >&2; exit 1; }
for tool in podman runc mmdebstrap curl jq; do
  command -v "$tool" >/dev/null || fail "$tool is missing (scripts/deps --container installs it)"
done
cleanup() {
  "${podman_run[@]}" rm -f "$name" >/dev/null 2>&1 || true
  "${podman_run[@]}" volume rm -f "$volume" >/dev/null 2>&1 || true
}
trap cleanup EXIT

"$source_dir/docker/base_image.sh"
build_start=$(date +%s.%N)
# The host's CA bundle, for npm behind a network that intercepts TLS (docker/Dockerfile).
build_log=$(mktemp)
"${podman_run[@]}" build --pull=never --network=host "${limits[@]}" \
  --secret id=ca_bundle,src=/etc/ssl/certs/ca-certificates.crt \
  --build-arg BASE=localhost/riser-base:bookworm -f "$source_dir/docker/Dockerfile" -t "$image" \
  "$source_dir" >"$build_log" 2>&1 || { tail -40 "$build_log"; fail "podman build failed"; }
warnings=$(grep -c -E "warning:|#pragma message" "$build_log" || true)
[[ $warnings == 0 ]] || { grep -B5 -E "warning:|#pragma message" "$build_log" | head -60; fail "the release build in the image printed $warnings warnings"; }
rm -f "$build_log"
build_s=$(awk "BEGIN { print $(date +%s.%N) - $build_start }")
size=$("${podman_run[@]}" image inspect --format '{{.Size}}' "$image")

port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
base=http://127.0.0.1:$port
start() {  # start: runs the image on the volume; sets ready_s, the seconds until /readyz is 200
  local begin
  begin=$(date +%s.%N)
  "${podman_run[@]}" run -d --name "$name" "${limits[@]}" -e RISER_TOKEN=$token \
    -p "127.0.0.1:$port:8080" -v "$volume:/var/lib/riser" "$image" >/dev/null
  for _ in $(seq 300); do
    curl -sf "$base/readyz" >/dev/null 2>&1 && break
    sleep 0.1
  done
  curl -sf "$base/readyz" >/dev/null || fail "riserd was not ready in 30 s: $("${podman_run[@]}" logs "$name" 2>&1 | tail -5)"
  ready_s=$(awk "BEGIN { print $(date +%s.%N) - $begin }")
}
wait_state() {  # wait_state ID STATE...: polls until the run is in one of the states (120 s)
  local id=$1; shift
  for _ in $(seq 600); do
    state=$(curl -sS "$base/api/v1/runs/$id" | jq -r .state)
    for want in "$@"; do [[ $state == "$want" ]] && return 0; done
    sleep 0.2
  done
  fail "run $id is $state, not $* after 120 s"
}
auth=(-H "Authorization: Bearer $token" -H 'Content-Type: application/json')

start
first_ready_s=$ready_s
code=$(curl -sS -o /dev/null -w '%{http_code}' -X POST -H 'Content-Type: application/json' \
  -d '{"preset":"inelastic"}' "$base/api/v1/runs")
[[ $code == 401 ]] || fail "a submission without the token answered $code, not 401"
short=$(curl -sS -X POST "${auth[@]}" -d '{"preset":"inelastic","overrides":{"time":{"end_s":0.005}}}' \
  "$base/api/v1/runs" | jq -r .id)
wait_state "$short" succeeded failed
[[ $state == succeeded ]] || fail "the short run $state"
work=$(mktemp -d)
curl -sSf -o "$work/results.h5" "$base/api/v1/runs/$short/results.h5"
/usr/bin/python3 - "$work/results.h5" <<'PYTHON' || fail "results.h5 does not read back"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    status = f.attrs["status"]
    assert (status.decode() if isinstance(status, bytes) else status) == "succeeded", status
    assert f.attrs["steps"] == 100, f.attrs["steps"]
    assert len(f["series/time"]) > 0
PYTHON
rm -rf "$work"

long=$(curl -sS -X POST "${auth[@]}" \
  -d '{"preset":"inelastic","overrides":{"time":{"end_s":1.0},"output":{"checkpoint_interval_s":0.001}}}' \
  "$base/api/v1/runs" | jq -r .id)
wait_state "$long" running
for _ in $(seq 300); do
  steps=$(curl -sS "$base/api/v1/runs/$long" | jq -r .progress.steps)
  (( steps >= 100 )) && break
  sleep 0.1
done
"${podman_run[@]}" stop --time 60 "$name" >/dev/null
exit_code=$("${podman_run[@]}" inspect --format '{{.State.ExitCode}}' "$name")
[[ $exit_code == 0 ]] || fail "riserd exited $exit_code on SIGTERM, not 0"
data=$("${podman_run[@]}" volume inspect --format '{{.Mountpoint}}' "$volume")
test -f "$data/runs/$long/checkpoint.bin" || fail "no checkpoint of $long in the volume after SIGTERM"
"${podman_run[@]}" rm "$name" >/dev/null
start
recovered=$(curl -sS "$base/healthz" | jq -r .recovered_at_start)
[[ $recovered == 1 ]] || fail "the restart recovered $recovered runs, not 1"
wait_state "$long" running
resumed_steps=$(curl -sS "$base/api/v1/runs/$long" | jq -r .progress.steps)
(( resumed_steps >= 100 )) || fail "the resumed run restarted from step $resumed_steps"

printf 'container: image %s MB, built in %.0f s, ready %.1f s after start (%.1f s after the restart);\n' \
  "$((size / 1000000))" "$build_s" "$first_ready_s" "$ready_s"
echo "container: a run with the token succeeded and its results.h5 opens; one without was refused (401);"
echo "container: SIGTERM exited 0 with run $long checkpointed at step >= 100; the restart resumed it"
