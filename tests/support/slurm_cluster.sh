#!/usr/bin/env bash
# A real single-node Slurm cluster on this machine, for the tests of riserd --executor slurm.
# Everything lives under one directory: slurm.conf, controller state, slurmd spool, logs and pid
# files. Runs as root (slurmctld, slurmd and the jobs run as root); needs Debian's slurm-wlm and
# munge (scripts/deps installs them).
#   tests/support/slurm_cluster.sh start DIR   creates DIR, writes DIR/slurm.conf (two free ports
#       on 127.0.0.1), starts munged if none answers, then slurmctld and slurmd, waits (at most
#       60 s) until the node is idle and prints SLURM_CONF=DIR/slurm.conf on stdout. Point
#       SLURM_CONF at that file for sbatch, squeue, scontrol and scancel. Idempotent: on a DIR
#       whose cluster is up it only prints the line; on a stopped DIR it starts again, keeping the
#       controller's state (job ids continue).
#   tests/support/slurm_cluster.sh stop DIR    kills the cluster's jobs, stops slurmd and
#       slurmctld (TERM, at most 15 s, then KILL) and any job step left behind, and stops munged
#       only if start launched it and no other cluster's daemons are running.
# The node has this machine's CPUs (nproc) and memory; memory is not a consumable resource
# (CR_Core), so jobs without --mem run side by side, one per CPU. No cgroups, no accounting (no
# sacct): job state is in squeue and, for MinJobAge (300 s) after the end, in scontrol show job.
# Diagnostics go to stderr; a failed start prints the tails of the daemons' logs.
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

# The pid in DIR/pids/NAME.pid if that process is alive and is NAME (not a reused pid).
live_pid() {
  local name=$1 file=$dir/pids/$1.pid pid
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
node_idle() { [[ "$(sinfo -h -N -n localhost -o %T 2>/dev/null)" == idle ]]; }
no_jobs() { [[ -z "$(squeue -h -o %A 2>/dev/null)" ]]; }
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
  if ! wait_for 15 live_pid "$name" >/dev/null; then
    say "$name did not start (pid $pid)"
    log_tails
    exit 1
  fi
}

start() {
  if [[ -f "$conf" ]] && live_pid slurmctld >/dev/null && live_pid slurmd >/dev/null \
    && node_idle; then
    echo "SLURM_CONF=$conf"
    return
  fi
  mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/pids"

  if ! munge_works; then
    mkdir -p /run/munge
    # --force: the key and /var/lib/munge belong to the munge user, not to root.
    munged --force --pid-file="$dir/pids/munged.pid" --log-file="$dir/log/munged.log" \
      --seed-file="$dir/state/munged.seed" </dev/null >>"$dir/log/munged.out" 2>&1 \
      || { say "munged failed"; log_tails; exit 1; }
    if ! wait_for 10 munge_works; then
      say "munge -n | unmunge does not work"
      log_tails
      exit 1
    fi
    echo yes >"$dir/pids/munged.ours"
  fi

  # The ports are chosen afresh unless a daemon of this DIR still runs on the old ones.
  if ! live_pid slurmctld >/dev/null && ! live_pid slurmd >/dev/null; then
    write_conf
  fi
  live_pid slurmctld >/dev/null || start_daemon slurmctld
  live_pid slurmd >/dev/null || start_daemon slurmd -N localhost

  if ! wait_for 60 node_idle; then
    say "the node is not idle after 60 s: $(sinfo -N -o '%N %T %E' 2>&1 | tr '\n' ' ')"
    log_tails
    exit 1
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

stop() {
  local pid ids=()
  if [[ -f "$conf" ]] && live_pid slurmctld >/dev/null; then
    # Jobs would outlive slurmd (their slurmstepd keeps running): cancel them first.
    mapfile -t ids < <(squeue -h -o %A 2>/dev/null || true)
    if [[ ${#ids[@]} -gt 0 ]]; then
      scancel --full --signal=KILL "${ids[@]}" 2>/dev/null || true
      scancel "${ids[@]}" 2>/dev/null || true
      wait_for 10 no_jobs || say "jobs still listed after 10 s: $(squeue -h -o '%A %T' | tr '\n' ' ')"
    fi
  fi
  if pid=$(live_pid slurmd); then stop_pid "$pid" slurmd; fi
  if pid=$(live_pid slurmctld); then stop_pid "$pid" slurmctld; fi

  # Job steps of this cluster still running (slurmstepd carries slurmd's SLURM_CONF).
  local steps=()
  for pid in $(ps -C slurmstepd -o pid= || true); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$conf"; then
      steps+=("$pid")
    fi
  done
  if [[ ${#steps[@]} -gt 0 ]]; then
    say "killing job steps left behind: ${steps[*]}"
    # shellcheck disable=SC2046
    kill -KILL "${steps[@]}" $(descendants "${steps[@]}") 2>/dev/null || true
  fi

  # munged only if start launched it, and no other cluster's daemons still use it.
  if [[ -f "$dir/pids/munged.ours" ]]; then
    # shellcheck disable=SC2009  # pgrep would count zombies, which linger here
    if ps -C slurmctld,slurmd -o stat= | grep -qv '^Z'; then
      say "munged left running: another cluster's slurmctld or slurmd uses it"
    elif pid=$(live_pid munged); then
      stop_pid "$pid" munged
    fi
    rm -f "$dir/pids/munged.ours"
  fi
}

"$command"
