#!/usr/bin/env bash
# Runs riser's four BM_DynamoScene scenes in DynamO (quasi-2D hard disks) and prints, per
# scene: simulated time, pair collisions, cell events, wall seconds and the rates.
#
#   usage: ./run_scenes.sh            (3 timed runs per scene, riser-like initial state)
#   env:   REPS=3                     timed runs per scene and mode
#          INIT=riser|dynamod         riser: random sequential addition + uniform [-1,1]
#                                     velocities (riser_init.py); dynamod: DynamO's own square
#                                     lattice + Gaussian velocities rescaled to <v_i^2> = 1/3
#          SEED=1                     base seed (dynamod -s, riser_init.py, dynarun -s)
#          ENDTIME_FACTOR=50          run length in initial Enskog mean free times
#          HERE=/tmp/riser-dynamo     where build.sh put its build (and count)
#          BUILD=$HERE/build          holds dynamod and dynarun (unmodified upstream build)
#          COUNT_BIN=$HERE/count/dynarun_count   instrumented dynarun that also counts
#                                     neighbour-list cell transitions (not timed; skipped if absent)
#          WORK=$HERE/runs            scratch directory for configs and outputs
#          ONLY=regex                 run only the scenes whose name matches (e.g. ONLY=1_)
#          IDLE_MIN=40 IDLE_WAIT=1200 before each timed run wait (up to IDLE_WAIT s) until the
#                                     machine is at least IDLE_MIN % idle over 1 s (2 cores:
#                                     40 % = at most about one other busy core); the idle
#                                     figure seen is printed with each run. IDLE_MIN=0 disables.
#
# Timed runs use the unmodified dynarun in two modes:
#   misc: DynamO's default, which loads only the minimal "Misc" output plugin (its
#         Timing/EventsPerSec is DynamO's own figure, measured from after the initial event
#         build to the end of the run);
#   E:    dynarun -E (equilibrate: no output plugin at all), timed by wall clock only.
# Wall seconds are the whole dynarun process (XML load, initial predictions, run, writing
# out.xml and the final config, uncompressed), by date +%s.%N around `/usr/bin/time -v dynarun`
# (time -v's own "Elapsed" has 10 ms resolution and is printed beside it, with user+sys CPU).
# Rates: collisions = pair (core) collisions only; "(pair+cell) events" adds the neighbour-list
# cell transitions counted by the instrumented build (DynamO itself does not count those in its
# event total, so its "events/s" is pair collisions per second here).
set -euo pipefail

SCRIPTS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
HERE="${HERE:-/tmp/riser-dynamo}"
BUILD="${BUILD:-$HERE/build}"
COUNT_BIN="${COUNT_BIN:-$HERE/count/dynarun_count}"
WORK="${WORK:-$HERE/runs}"
REPS="${REPS:-3}"
INIT="${INIT:-riser}"
SEED="${SEED:-1}"
ENDTIME_FACTOR="${ENDTIME_FACTOR:-50}"
DYNAMOD="$BUILD/dynamod"
DYNARUN="$BUILD/dynarun"
[ -x "$DYNAMOD" ] && [ -x "$DYNARUN" ] || { echo "need $DYNAMOD and $DYNARUN" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "need /usr/bin/time (apt-get install time)" >&2; exit 1; }
mkdir -p "$WORK"

N=7056   # 84 x 84 disks
ONLY="${ONLY:-.}"
IDLE_MIN="${IDLE_MIN:-40}"
IDLE_WAIT="${IDLE_WAIT:-1200}"

idle_pct() {  # machine-wide idle % over 1 s, from /proc/stat
  local a b
  a=($(head -1 /proc/stat)); sleep 1; b=($(head -1 /proc/stat))
  local tot=0 i
  for i in 1 2 3 4 5 6 7 8; do tot=$((tot + b[i] - a[i])); done
  echo $(( 100 * (b[4] - a[4] + b[5] - a[5]) / (tot > 0 ? tot : 1) ))
}
wait_idle() {  # sets IDLE to the last idle % seen
  local waited=0
  IDLE=$(idle_pct)
  while [ "$IDLE" -lt "$IDLE_MIN" ] && [ "$waited" -lt "$IDLE_WAIT" ]; do
    sleep 9; waited=$((waited + 10)); IDLE=$(idle_pct)
  done
  [ "$IDLE" -ge "$IDLE_MIN" ] || IDLE="${IDLE}(busy!)"
}

# Scene table: name area_fraction restitution (scene 2 of riser = scene 1 here, see README.md)
SCENES=("1_elastic_phi0.30 0.30 1.0" "3_cooling_phi0.05 0.05 0.9" "4_cooling_phi0.30 0.30 0.9")

params() {  # phi -> "density L tmf tend"  (reduced units sigma = m = 1, T/m = 1/3 per component)
  python3 - "$1" "$ENDTIME_FACTOR" <<'EOF'
import math, sys
phi, f = float(sys.argv[1]), float(sys.argv[2])
N = 7056
L = math.sqrt(N * math.pi / 4 / phi)
n = N / L**2                       # = 4 phi / pi, dynamod's 2D "density" N sigma^2 / A
g = (1 - 7 * phi / 16) / (1 - phi) ** 2
tmf = 1 / (2 * n * g * math.sqrt(math.pi / 3))
print(repr(n), repr(L), repr(tmf), repr(f * tmf))
EOF
}

extract() {  # out.xml time.log -> "simtime pair_events all_events dynamo_runtime dynamo_evps wall Tend/Tmax Pz"
  python3 - "$1" "$2" <<'EOF'
import sys, re, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
m = r.find("Misc")
d = m.find("Duration").attrib
pairs = sum(int(e.get("Count")) for e in m.find("EventCounters")
            if e.get("Type") == "Interaction")
t = m.find("Timing").attrib
T = m.find("Temperature").attrib
pz = float(m.find("SystemMomentum/Current").get("z"))
txt = open(sys.argv[2]).read()
w = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", txt).group(1).split(":")
wall = sum(float(x) * 60 ** i for i, x in enumerate(reversed(w)))
cpu = sum(float(re.search(k + r" \(seconds\): (\S+)", txt).group(1)) for k in ("User time", "System time"))
print(d["Time"], pairs, d["Events"], t["RuntimeSeconds"], t["EventsPerSec"], wall,
      float(T["Current"]) / float(T["Max"]), pz, round(cpu, 2))
EOF
}

wall_of() {
  python3 - "$1" <<'EOF'
import re, sys
w = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", open(sys.argv[1]).read()).group(1).split(":")
print(sum(float(x) * 60 ** i for i, x in enumerate(reversed(w))))
EOF
}

median() { python3 -c 'import statistics,sys; print(statistics.median(float(x) for x in sys.argv[1:]))' "$@"; }

echo "# DynamO $(basename "$DYNARUN") from $BUILD; INIT=$INIT SEED=$SEED REPS=$REPS run length ${ENDTIME_FACTOR} t_mf"
echo "# host: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
SUMMARY=()
for s in "${SCENES[@]}"; do
  read -r name phi e <<<"$s"
  [[ "$name" =~ $ONLY ]] || continue
  read -r dens L tmf tend <<<"$(params "$phi")"
  dir="$WORK/$name"; mkdir -p "$dir"; cd "$dir"
  # 2D mode of dynamod's packer mode 0: simple-cubic lattice (--i1 2), rectangular box, one
  # unit cell in z: 2D density definition, thin periodic z of 4.0000001 sigma, v_z = 0.
  # --rescale-T 2/9: DynamO's kT = m<v^2>/3 (3 DOF) -> <vx^2> = <vy^2> = 1/3.
  "$DYNAMOD" -m 0 -x 84 -y 84 -z 1 --rectangular-box --i1 2 -d "$dens" --f1 "$e" \
    --rescale-T 0.2222222222222222 -s "$SEED" -o lattice.xml >dynamod.log 2>&1
  if [ "$INIT" = riser ]; then
    python3 "$SCRIPTS/riser_init.py" lattice.xml config.xml "$((SEED * 10 + ${name%%_*}))" >riser_init.log
  else
    cp lattice.xml config.xml
  fi
  fail() { echo "config check failed: $*" >&2; exit 1; }
  python3 - config.xml "$L" <<'EOF2' || fail "diameter / box side / z"
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
d = float(r.find("Simulation/Interactions/Interaction").get("Diameter"))
sz = r.find("Simulation/SimulationSize")
L = float(sys.argv[2])
ok = abs(d - 1) < 1e-12 and abs(float(sz.get("x")) - L) < 1e-9 * L and abs(float(sz.get("y")) - L) < 1e-9 * L
ok = ok and all(float(v.get("z")) == 0 for v in r.iter("V")) and len(r.findall("ParticleData/Pt")) == 7056
sys.exit(0 if ok else 1)
EOF2
  if [ "$e" != "1.0" ]; then grep -q 'Elasticity="0.9' config.xml || fail "elasticity"
  elif grep -q Elasticity config.xml; then fail "elastic scene has an Elasticity"; fi
  # no thermostat / rescaler / any system event, no locals or globals in the config
  grep -Eq '<SystemEvents ?/>' config.xml || fail "system events present"
  grep -Eq '<Globals ?/>' config.xml || fail "globals present"
  grep -Eq '<Locals ?/>' config.xml || fail "locals present"

  echo
  echo "== scene $name: phi=$phi e=$e L=$L t_mf=$tmf end time=$tend (reduced units)"
  [ "$INIT" = riser ] && cat riser_init.log

  cell_events=""
  if [ -x "$COUNT_BIN" ]; then
    "$COUNT_BIN" config.xml -f "$tend" -s "$SEED" -p 1000000000 -o count_end.xml \
      --out-data-file count_out.xml >count.log 2>count.err
    cell_events="$(awk '/^CELL_EVENTS/{print $2}' count.err)"
    count_pairs="$(python3 -c 'import sys,xml.etree.ElementTree as ET; print(ET.parse(sys.argv[1]).getroot().find("Misc/Duration").get("TwoParticleEvents"))' count_out.xml)"
  fi

  rates=(); walls=(); devps=(); ewalls=(); eps_wall=()
  for k in $(seq 1 "$REPS"); do
    wait_idle
    t0=$(date +%s.%N)
    /usr/bin/time -v "$DYNARUN" config.xml -f "$tend" -s "$SEED" -p 1000000000 \
      -o "end_$k.xml" --out-data-file "out_$k.xml" >"run_$k.log" 2>"time_$k.log"
    t1=$(date +%s.%N)
    read -r simt pairs events druntime devs twall tratio pz cpu <<<"$(extract "out_$k.xml" "time_$k.log")"
    wall=$(python3 -c "print(round($t1 - $t0, 4))")
    cpw=$(python3 -c "print($pairs / $wall)")
    line="  misc run $k (idle before ${IDLE}%): sim time $simt, pair collisions $pairs, DynamO events $events, DynamO runtime ${druntime}s, DynamO events/s $devs, wall ${wall}s (time -v: ${twall}s, user+sys ${cpu}s), collisions/wall-s $cpw"
    if [ -n "$cell_events" ]; then
      epw=$(python3 -c "print(($pairs + $cell_events) / $wall)")
      line="$line, (pair+cell) events/wall-s $epw"; eps_wall+=("$epw")
    fi
    echo "$line"
    rates+=("$cpw"); walls+=("$wall"); devps+=("$devs")
    wait_idle
    t0=$(date +%s.%N)
    /usr/bin/time -v "$DYNARUN" config.xml -f "$tend" -s "$SEED" -p 1000000000 -E \
      -o "endE_$k.xml" --out-data-file "outE_$k.xml" >"runE_$k.log" 2>"timeE_$k.log"
    t1=$(date +%s.%N)
    ewall=$(python3 -c "print(round($t1 - $t0, 4))"); ewalls+=("$ewall")
    echo "  -E   run $k (idle before ${IDLE}%): wall ${ewall}s (time -v: $(wall_of "timeE_$k.log")s), collisions/wall-s $(python3 -c "print($pairs / $ewall)")"
  done

  # physics checks on the last misc run
  python3 - "end_$REPS.xml" "$pairs" "$N" "$ENDTIME_FACTOR" "$e" "$tratio" "$pz" "${count_pairs:-}" <<'EOF'
import math, sys, xml.etree.ElementTree as ET
end, pairs, N, f, e, tratio, pz, cp = sys.argv[1:]
pairs, N, f, e = int(pairs), int(N), float(f), float(e)
r = ET.parse(end).getroot()
vz = max(abs(float(v.get("z"))) for v in r.iter("V"))
z = max(abs(float(p.get("z"))) for p in r.iter("P"))
print("  checks: max |v_z| = %g, max |z| = %g, total P_z = %s" % (vz, z, pz))
per = 2 * pairs / (N * f)
if e == 1.0:
    print("  checks: collisions per particle per initial t_mf = %.4f (Enskog-Henderson: 1)" % per)
else:
    t0 = 4 / (1 - e * e)            # Haff time in t_mf: T = T0 / (1 + t/t0)^2
    pred = t0 * math.log(1 + f / t0)
    print("  checks: collisions per particle = %.2f, Haff's law predicts %.2f (ratio %.3f); "
          "T_end/T_0 = %.4f, Haff %.4f" % (2 * pairs / N, pred, 2 * pairs / N / pred,
                                           float(tratio), 1 / (1 + f / t0) ** 2))
if cp:
    print("  checks: instrumented run pair collisions %s (%s the timed runs)" %
          (cp, "same as" if int(cp) == pairs else "DIFFERENT FROM"))
EOF
  mc=$(median "${rates[@]}"); mw=$(median "${walls[@]}"); md=$(median "${devps[@]}"); mew=$(median "${ewalls[@]}")
  mce=$(python3 -c "print($pairs / $mew)")
  if [ -n "$cell_events" ]; then
    me=$(median "${eps_wall[@]}")
    mde=$(python3 -c "print($md * ($pairs + $cell_events) / $pairs)")
  else me="n/a"; mde="n/a"; cell_events="n/a"; fi
  echo "  MEDIAN: sim time $simt, pair collisions $pairs, cell events $cell_events, wall ${mw}s,"
  echo "          collisions/wall-s $mc, (pair+cell) events/wall-s $me,"
  echo "          DynamO-reported collisions/s $md, (pair+cell) events per DynamO-timed s $mde,"
  echo "          -E (no plugins) wall ${mew}s -> collisions/wall-s $mce"
  SUMMARY+=("$(python3 -c 'import sys; a = sys.argv[1:]; f = lambda x: "%12.0f" % float(x) if x != "n/a" else "%12s" % x
print("%-20s %10.3f %9s %9s %8.3f %s %s %s %s %s" % (a[0], float(a[1]), a[2], a[3], float(a[4]), f(a[5]), f(a[6]), f(a[7]), f(a[8]), f(a[9])))' \
    "$name" "$simt" "$pairs" "$cell_events" "$mw" "$mc" "$me" "$md" "$mde" "$mce")")
done

echo
echo "# medians of $REPS runs (scene 2 of riser = scene 1: same DynamO run)"
printf '%-20s %10s %9s %9s %8s %12s %12s %12s %12s %12s\n' scene sim_time pairs cell_ev wall_s coll/wall-s ev/wall-s dyn_coll/s dyn_ev/s E:coll/wall-s
for l in "${SUMMARY[@]}"; do echo "$l"; done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
