#!/usr/bin/env bash
# A single-node Slurm cluster on 127.0.0.1, for CI and for trying the sweep
# job arrays of docs/sweeps.md on one machine (Debian 12's slurmctld, slurmd,
# slurm-client and munge; scripts/install-deps.sh installs them). As root.
#
#   scripts/slurm-local.sh start DIR   # DIR: a fresh directory (mktemp -d); writes DIR/slurm.conf
#   export SLURM_CONF=DIR/slurm.conf   # what sbatch, squeue, sinfo and the slurm test read
#   scripts/slurm-local.sh stop DIR    # cancels the cluster's jobs, stops the three daemons by their pids
#
# Debian starts no service on install and ships no slurm.conf: this script
# writes one into DIR (select/cons_tres, proctrack/linuxproc, task/none, no
# accounting, no cgroup plugin -- those hang job steps in containers), with
# fresh state and spool directories under DIR, and starts munged (as the
# munge user, socket in /run/munge), slurmctld and slurmd in the foreground
# in the background, their pids in DIR/*.pid. `start` waits until sinfo shows
# the node idle, at most SIMCHAIR_SLURM_START_TIMEOUT s (default 60); else it
# prints the daemons' logs, stops them and exits 1. Ports:
# SIMCHAIR_SLURM_PORT (slurmctld, default 6817) and the next one (slurmd).
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
dir=$2
timeout_s=${SIMCHAIR_SLURM_START_TIMEOUT:-60}
port=${SIMCHAIR_SLURM_PORT:-6817}
node=$(hostname -s)
export SLURM_CONF="$dir/slurm.conf"

log() { echo "slurm-local: $*"; }

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

stop_pids() {  # stop_pids NAME...: TERM to each at once, up to 10 s for all, then KILL
  local name pid file pids=()
  for name in "$@"; do
    file="$dir/$name.pid"
    [ -f "$file" ] || continue
    pid=$(cat "$file")
    rm -f "$file"
    kill -0 "$pid" 2>/dev/null || continue
    kill -TERM "$pid" 2>/dev/null || true
    pids+=("$name:$pid")
  done
  local started=$SECONDS entry alive
  for _ in $(seq 1 100); do
    alive=0
    for entry in "${pids[@]}"; do kill -0 "${entry#*:}" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for entry in "${pids[@]}"; do
    if kill -0 "${entry#*:}" 2>/dev/null; then
      log "${entry%%:*} (pid ${entry#*:}) did not stop on TERM in 10 s; KILL"
      kill -KILL "${entry#*:}" 2>/dev/null || true
    fi
    log "stopped ${entry%%:*} (pid ${entry#*:}) in $((SECONDS - started)) s"
  done
}

show_logs() {
  for f in "$dir"/log/*; do
    [ -f "$f" ] || continue
    echo "----- $f (last 40 lines)"
    tail -n 40 "$f"
  done
}

stop_all() {
  if pid_alive "$dir/slurmctld.pid"; then
    # Jobs first: their slurmstepd processes would outlive slurmd.
    local jobs
    jobs=$(squeue -h -o %A 2>/dev/null || true)
    if [ -n "$jobs" ]; then
      log "cancelling jobs: $(echo $jobs)"
      # shellcheck disable=SC2086
      scancel $jobs 2>/dev/null || true
      for _ in $(seq 1 100); do [ -z "$(squeue -h -o %A 2>/dev/null)" ] && break; sleep 0.1; done
    fi
  fi
  stop_pids slurmd slurmctld
  stop_pids munged  # last: the other two authenticate through it until they end
  rm -rf "$dir/state" "$dir/spool"
}

start() {
  for tool in munged slurmctld slurmd sinfo sbatch; do
    command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] ||
      { log "$tool not found: install munge slurmctld slurmd slurm-client (scripts/install-deps.sh)"; exit 1; }
  done
  [ "$(id -u)" -eq 0 ] || { log "must run as root (munged runs as the munge user, slurmd as root)"; exit 1; }
  mkdir -p "$dir"
  if [ -e "$dir/slurm.conf" ]; then log "$dir already holds a cluster; give a fresh directory"; exit 1; fi
  chmod 0755 "$dir"
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  local t0=$SECONDS

  # munge: the key Debian's package made, the socket directory /run/munge.
  [ -f /etc/munge/munge.key ] || { log "/etc/munge/munge.key missing (reinstall munge)"; exit 1; }
  install -d -o munge -g munge -m 0755 /run/munge
  setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground \
    --pid-file=/run/munge/munged.pid >"$dir/log/munged.out" 2>&1 &
  echo $! >"$dir/munged.pid"
  for _ in $(seq 1 100); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
  if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    log "munged did not answer in 10 s"; cat "$dir/log/munged.out" /var/log/munge/munged.log 2>/dev/null | tail -n 20
    stop_all; exit 1
  fi

  # The node line as slurmd sees the machine (a mismatch drains the node).
  local hardware
  hardware=$(/usr/sbin/slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //')
  cat >"$SLURM_CONF" <<EOF
# Written by scripts/slurm-local.sh: one node, $node, on 127.0.0.1.
ClusterName=simchair-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/state/slurmctld.pid
SlurmdPidFile=$dir/spool/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
MinJobAge=600
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

  /usr/sbin/slurmctld -D -i >"$dir/log/slurmctld.out" 2>&1 &
  echo $! >"$dir/slurmctld.pid"
  /usr/sbin/slurmd -D >"$dir/log/slurmd.out" 2>&1 &
  echo $! >"$dir/slurmd.pid"

  local state=""
  while [ $((SECONDS - t0)) -lt "$timeout_s" ]; do
    state=$(sinfo -h -N -n "$node" -o %T 2>/dev/null || true)
    [ "$state" = "idle" ] && break
    for d in munged slurmctld slurmd; do
      pid_alive "$dir/$d.pid" || { log "$d exited during start"; state="dead"; break 2; }
    done
    sleep 0.5
  done
  if [ "$state" != "idle" ]; then
    log "node $node not idle after $((SECONDS - t0)) s (sinfo state: '${state:-no answer}'); daemon logs:"
    show_logs
    stop_all
    exit 1
  fi
  log "cluster up in $((SECONDS - t0)) s: node $node idle, SLURM_CONF=$SLURM_CONF" \
      "(pids munged $(cat "$dir/munged.pid"), slurmctld $(cat "$dir/slurmctld.pid"), slurmd $(cat "$dir/slurmd.pid"))"
  sinfo
}

case $action in
  start) start ;;
  stop) stop_all ;;
  *) usage ;;
esac
