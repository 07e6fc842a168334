#!/usr/bin/env bash
# A real single-node Slurm cluster on this machine, for the tests of riserd --executor slurm.
# Everything lives under one directory: slurm.conf, controller state, slurmd spool, logs and pid
# files. Runs as root (slurmctld, slurmd and the jobs run as root); needs Debian's slurm-wlm and
# munge (scripts/deps installs them).
#   tests/support/slurm_cluster.sh start DIR   creates DIR, writes DIR/slurm.conf (two free ports
#       on 127.0.0.1), starts munged if none answers, then slurmctld and slurmd, waits (at most
#       60 s in all) until the node is idle and a probe job (named slurm_cluster-probe) has run
#       to COMPLETED, and prints SLURM_CONF=DIR/slurm.conf on stdout (about 3 s). Point
#       SLURM_CONF at that file for sbatch, squeue, scontrol and scancel. Idempotent: on a DIR
#       whose cluster is up it only prints the line; on a stopped DIR it starts again, keeping the
#       controller's state (job ids continue).
#   tests/support/slurm_cluster.sh stop DIR    kills the cluster's jobs, stops slurmd and
#       slurmctld (TERM, at most 15 s, then KILL) and any job step left behind, and stops munged
#       if a start launched it (a munged that was running before is left alone) and no other
#       cluster's slurmctld or slurmd still runs.
# The node has this machine's CPUs (nproc) and memory; memory is not a consumable resource
# (CR_Core), so jobs without --mem run side by side, one per CPU. No cgroups, no accounting (no
# sacct): job state is in squeue and, for MinJobAge (300 s) after the end, in scontrol show job.
# Diagnostics go to stderr; a failed start prints the tails of the daemons' logs and stops what it
# started.
set -euo pipefail

usage() { echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; }
[[ $# -eq 2 ]] || usage
command=$1
dir=$2
[[ "$command" == start || "$command" == stop ]] || usage
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
conf=$dir/slurm.conf
export SLURM_CONF=$conf

say() { echo "slurm_cluster: $*" >&2; }

# A munged that start launched (for any DIR) writes this pid file; stop stops only that one.
munged_pid_file=/run/munge/slurm_cluster-munged.pid

# The pid in DIR/pids/NAME.pid (or FILE) if that process is alive and is NAME (not a reused pid).
live_pid() {
  local name=$1 file=${2:-$dir/pids/$1.pid} pid
  [[ -s "$file" ]] || return 1
  pid=$(<"$file")
  [[ "$pid" =~ ^[0-9]+$ ]] || return 1
  [[ "$(cat "/proc/$pid/comm" 2>/dev/null)" == "$name" ]] || return 1
  not_alive "$pid" && return 1
  echo "$pid"
}

# Polls COMMAND every 0.1 s until it succeeds, for at most SECONDS (a fraction is fine).
wait_for() {
  local seconds=$1; shift
  local deadline=$(( $(date +%s%N) + ${seconds%.*} * 1000000000 ))
  until "$@"; do
    (( $(date +%s%N) < deadline )) || return 1
    sleep 0.1
  done
}

munge_works() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }
# The node answers and takes jobs: idle, or mixed or allocated when jobs run (a trailing * or ~
# would mean not responding or powered down; drained, down are not taken).
node_up() { [[ "$(sinfo -h -N -n localhost -o %T 2>/dev/null)" =~ ^(idle|mixed|allocated)$ ]]; }
no_jobs() { [[ -z "$(squeue -h -o %A 2>/dev/null)" ]]; }
job_gone() { [[ -z "$(squeue -h -j "$1" -o %T 2>/dev/null)" ]]; }
job_state() { scontrol show job "$1" 2>&1 | sed -n 's/^ *JobState=\([^ ]*\).*/\1/p'; }
# Gone, or a zombie nobody has reaped yet (kill -0 succeeds on those).
not_alive() { [[ "$(ps -o stat= -p "$1" 2>/dev/null)" != [^Z]* ]]; }

log_tails() {
  local log
  for log in "$dir"/log/*; do
    [[ -f "$log" ]] || continue
    echo "--- tail of $log" >&2
    tail -n 25 "$log" >&2
  done
}

# A start that failed: the reason and the logs' tails on stderr; what it started is stopped (the
# logs stay in DIR/log).
fail() {
  say "$*"
  log_tails
  stop >/dev/null 2>&1 || true
  exit 1
}

# Two TCP ports free on 127.0.0.1 at this moment (for SlurmctldPort and SlurmdPort).
free_ports() {
  if command -v python3 >/dev/null; then
    python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))'
  else
    local ports=() port
    while [[ ${#ports[@]} -lt 2 ]]; do
      port=$(( 20000 + RANDOM % 20000 ))
      [[ " ${ports[*]} " == *" $port "* ]] && continue
      (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || ports+=("$port")
    done
    echo "${ports[@]}"
  fi
}

write_conf() {
  local ports cpus memory
  read -r -a ports <<<"$(free_ports)"
  cpus=$(nproc)
  memory=$(( $(awk '/^MemTotal:/ { print $2 }' /proc/meminfo) / 1024 ))  # MiB, what slurmd finds
  cat >"$conf.new" <<EOF
# Written by tests/support/slurm_cluster.sh: a single-node cluster under $dir.
ClusterName=riser
SlurmctldHost=localhost
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/pids/slurmctld.pid
SlurmdPidFile=$dir/pids/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups on this machine, no accounting (no slurmdbd, so no sacct).
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
# Listen on 127.0.0.1 only (the node name and the controller host resolve to it).
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
# Cores are allocated, memory is not (the default CR_Core_Memory gives a job without --mem the
# whole node's memory, so jobs would run one at a time).
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
# A batch job starts at the controller's next one-second tick after sbatch (0.5 s median, 1.1 s
# at most, measured here): batch_sched_delay's default 3 s would make that 2.5 s. sched/builtin is
# plain FIFO (sched/backfill measured the same).
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
# Finished jobs stay in scontrol show job for MinJobAge seconds; time limits: TERM, KillWait
# seconds, then KILL (OverTimeLimit 0).
MinJobAge=300
KillWait=30
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=riser Nodes=localhost Default=YES MaxTime=UNLIMITED State=UP
EOF
  mv "$conf.new" "$conf"
}

# Starts slurmctld or slurmd in the foreground mode of its own session, detached from the
# caller's terminal and pipes, and waits (at most 15 s) for the pid file it writes.
start_daemon() {
  local name=$1; shift
  local pid
  rm -f "$dir/pids/$name.pid"
  setsid "$name" -D -f "$conf" "$@" </dev/null >>"$dir/log/$name.out" 2>&1 &
  pid=$!
  wait_for 15 live_pid "$name" >/dev/null || fail "$name did not start (pid $pid)"
}

start() {
  local started=$SECONDS probe
  if [[ -f "$conf" ]] && live_pid slurmctld >/dev/null && live_pid slurmd >/dev/null \
    && node_up; then
    echo "SLURM_CONF=$conf"
    return
  fi
  mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/pids"

  if ! munge_works; then
    mkdir -p /run/munge
    # --force: the key and /var/lib/munge belong to the munge user, not to root.
    munged --force --pid-file="$munged_pid_file" --log-file="$dir/log/munged.log" \
      --seed-file="$dir/state/munged.seed" </dev/null >>"$dir/log/munged.out" 2>&1 \
      || fail "munged failed"
    wait_for 10 munge_works || fail "munge -n | unmunge does not work"
  fi

  # The ports are chosen afresh unless a daemon of this DIR still runs on the old ones.
  if ! live_pid slurmctld >/dev/null && ! live_pid slurmd >/dev/null; then
    write_conf
  fi
  live_pid slurmctld >/dev/null || start_daemon slurmctld
  live_pid slurmd >/dev/null || start_daemon slurmd -N localhost

  wait_for $(( 60 - (SECONDS - started) )) node_up \
    || fail "the node is not up within 60 s: $(sinfo -N -o '%N %T %E' 2>&1 | tr '\n' ' ')"
  # The controller's scheduler first runs about 3 s after slurmctld starts: a job submitted
  # before then waits for it. A probe job, run to COMPLETED, covers that and job launch.
  probe=$(sbatch --parsable --job-name=slurm_cluster-probe --chdir="$dir" --output=/dev/null \
    --wrap true 2>&1) || fail "sbatch of the probe job failed: $probe"
  if ! wait_for $(( 60 - (SECONDS - started) )) job_gone "$probe" \
    || [[ "$(job_state "$probe")" != COMPLETED ]]; then
    fail "the probe job $probe did not complete within 60 s: $(job_state "$probe")"
  fi
  echo "SLURM_CONF=$conf"
}

# Sends TERM, waits at most 15 s, then KILL and at most 5 s more.
stop_pid() {
  local pid=$1 name=$2
  kill -TERM "$pid" 2>/dev/null || return 0
  wait_for 15 not_alive "$pid" && return 0
  say "$name (pid $pid) ignored TERM for 15 s: KILL"
  kill -KILL "$pid" 2>/dev/null || true
  wait_for 5 not_alive "$pid" || say "$name (pid $pid) still alive after KILL"
}

# The processes below the PIDs given, at any depth.
descendants() {
  local pid child
  for pid in "$@"; do
    for child in $(pgrep -P "$pid" || true); do
      echo "$child"
      descendants "$child"
    done
  done
}

# The slurmstepd processes of this cluster (they carry slurmd's SLURM_CONF in their environment).
job_steps() {
  local pid
  for pid in $(ps -C slurmstepd -o pid= || true); do
    if tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ" | grep -qxF "SLURM_CONF=$conf"; then
      echo "$pid"
    fi
  done
}

stop() {
  local pid ids=() steps=()
  # Jobs would outlive slurmd (their slurmstepd keeps running), and a cancelled job's processes
  # get KillWait (30 s) between TERM and KILL: the jobs are cancelled, so that the controller's
  # state has them ended, and their processes are killed at once. Each slurmstepd then reports
  # its job's end and exits by itself.
  if [[ -f "$conf" ]] && live_pid slurmctld >/dev/null; then
    mapfile -t ids < <(squeue -h -o %A 2>/dev/null || true)
    if [[ ${#ids[@]} -gt 0 ]]; then
      scancel "${ids[@]}" 2>/dev/null || true
    fi
  fi
  mapfile -t steps < <(job_steps)
  if [[ ${#steps[@]} -gt 0 ]]; then
    # shellcheck disable=SC2046
    kill -KILL $(descendants "${steps[@]}") 2>/dev/null || true
  fi
  if [[ ${#ids[@]} -gt 0 ]]; then
    wait_for 10 no_jobs || say "jobs still listed after 10 s: $(squeue -h -o '%A %T' | tr '\n' ' ')"
  fi
  if pid=$(live_pid slurmd); then stop_pid "$pid" slurmd; fi
  if pid=$(live_pid slurmctld); then stop_pid "$pid" slurmctld; fi

  mapfile -t steps < <(job_steps)
  if [[ ${#steps[@]} -gt 0 ]]; then
    say "killing job steps left behind: ${steps[*]}"
    # shellcheck disable=SC2046
    kill -KILL "${steps[@]}" $(descendants "${steps[@]}") 2>/dev/null || true
  fi

  # munged only if a start launched it, and when no other cluster's daemons use it (the last
  # cluster's stop stops it).
  if pid=$(live_pid munged "$munged_pid_file"); then
    # shellcheck disable=SC2009  # pgrep would count zombies, which linger here
    if ! ps -C slurmctld,slurmd -o stat= | grep -qv '^Z'; then
      stop_pid "$pid" munged
      rm -f "$munged_pid_file"
    fi
  fi
}

"$command"
