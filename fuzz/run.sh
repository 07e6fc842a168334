#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default 15), from a corpus
# of the seeds in fuzz/seeds, the presets (for the case reader) and the regression inputs in
# fuzz/regressions, which are first run once each as tests of their own. Prints per target the
# executions, the coverage libFuzzer reached and the crashes (none, or the run fails).
#   fuzz/run.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
seconds="${1:-15}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source_dir="$(dirname "$here")"
build="${2:-$source_dir/build/fuzz}"
command -v clang++ >/dev/null || { echo "fuzz/run.sh: clang++ is needed (apt-get install clang)" >&2; exit 1; }
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-DNDEBUG >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --build "$build" -j2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; echo "FAIL: the fuzz targets do not build"; exit 1; }
status=0
for target in case_reader merge_patch request_target subscription api_router study_reader; do
  corpus="$work/$target"
  mkdir -p "$corpus"
  [ -d "$here/seeds/$target" ] && cp "$here/seeds/$target"/* "$corpus"/
  cp "$here/regressions/$target"/* "$corpus"/
  if [ "$target" = case_reader ]; then
    for preset in "$source_dir"/configs/*/*.json; do cp "$preset" "$corpus/$(basename "$(dirname "$preset")")_$(basename "$preset")"; done
  fi
  if [ "$target" = study_reader ]; then
    cp "$source_dir"/configs/studies/*.json "$corpus"/
  fi
  # 100 000 levels of nesting once overflowed the stack: made here rather than stored (600 kB).
  if [ "$target" = case_reader ] || [ "$target" = merge_patch ]; then
    python3 -c 'import sys; sys.stdout.write("{\"a\": " * 100000 + "1" + "}" * 100000)' > "$corpus/nested_100000"
  fi
  if [ "$target" = api_router ]; then
    python3 -c 'import sys; sys.stdout.write("POST /api/v1/runs\ncontent-type: application/json\n\n{\"preset\": \"inelastic\", \"overrides\": {\"x\": " + "{\"a\": " * 100000 + "1" + "}" * 100000 + "}}")' > "$corpus/overrides_nested_100000"
  fi
  # The regressions, once each: a crash on any of them fails the run at once.
  "$build/${target}_fuzz" -runs=1 "$here/regressions/$target"/* >"$work/$target.regressions.log" 2>&1 ||
    { cat "$work/$target.regressions.log"; echo "FAIL: $target on its regression inputs"; status=1; continue; }
  log="$work/$target.log"
  if "$build/${target}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -artifact_prefix="$work/$target-" "$corpus" >"$log" 2>&1; then
    summary="$(grep -E '^#[0-9]+' "$log" | tail -1)"
    echo "$target: $(echo "$summary" | grep -oE '^#[0-9]+' | tr -d '#') executions in ${seconds} s, $(echo "$summary" | grep -oE 'cov: [0-9]+' ) edges, $(echo "$summary" | grep -oE 'ft: [0-9]+') features, 0 crashes, $(ls "$here/regressions/$target" | wc -l) regression inputs pass"
  else
    tail -40 "$log"
    echo "FAIL: $target found a crash; the input is:"
    ls "$work/$target-"* 2>/dev/null || true
    for artifact in "$work/$target-"*; do [ -f "$artifact" ] && base64 "$artifact"; done
    status=1
  fi
done
exit "$status"
