#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the tests that submit job arrays:
#   scripts/slurm-local.sh start   installs Debian's slurmctld, slurmd, slurm-client and munge
#                                  (once), writes a one-node slurm.conf (all CPUs, ProctrackType
#                                  linuxproc, TaskPlugin none: no cgroups needed), starts munged,
#                                  slurmctld and slurmd, and waits until the node is idle
#   scripts/slurm-local.sh stop    stops the three daemons and removes the job state
# Needs root (a CI container). Exits non-zero with the reason on stderr when it cannot: the
# caller prints SKIPPED and goes on.
set -euo pipefail

state=/var/spool/roadchaos-slurm
conf=/etc/slurm/slurm.conf

fail() {
  echo "slurm-local: $*" >&2
  exit 1
}

stop() {
  pkill -x slurmd 2>/dev/null || true
  pkill -x slurmctld 2>/dev/null || true
  pkill -x munged 2>/dev/null || true
  # the daemons save their state as they shut down: wait for them (10 s at most, then kill)
  # before the state is removed, or rm races with their last writes
  local _ d
  for _ in $(seq 50); do
    pgrep -x slurmd > /dev/null || pgrep -x slurmctld > /dev/null || pgrep -x munged > /dev/null \
      || break
    sleep 0.2
  done
  for d in slurmd slurmctld munged; do
    pkill -9 -x "$d" 2>/dev/null || true
  done
  rm -rf "$state"
}

start() {
  [ "$(id -u)" = 0 ] || fail "needs root to install and start the daemons"
  if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null \
    || ! command -v sbatch > /dev/null || ! command -v munged > /dev/null; then
    command -v apt-get > /dev/null || fail "no apt-get to install Slurm from Debian's packages"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq > /dev/null 2>&1 || true
    apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge \
      > /dev/null 2>&1 || fail "apt-get install slurmctld slurmd slurm-client munge failed"
  fi
  stop
  local host cpus mem
  host=$(hostname -s)
  cpus=$(nproc)
  # what slurmd will find, less a margin, so that the node is not drained for too little memory
  mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
  mkdir -p /etc/slurm "$state/ctld" "$state/d" /run/munge /var/log/munge /var/lib/munge
  cat > "$conf" << EOF
# written by roadchaos scripts/slurm-local.sh: one node, for tests
ClusterName=roadchaos-local
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/d
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
SchedulerParameters=defer_batch
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  # munge: a key (Debian's postinst makes one; a container may lack it), then the daemon
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2> /dev/null
  fi
  if id munge > /dev/null 2>&1; then
    chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge
    chmod 0400 /etc/munge/munge.key
    runuser -u munge -- /usr/sbin/munged || fail "munged did not start"
  else
    chmod 0400 /etc/munge/munge.key
    /usr/sbin/munged --force || fail "munged did not start"
  fi
  slurmctld || fail "slurmctld did not start (see $state/slurmctld.log)"
  slurmd || fail "slurmd did not start (see $state/slurmd.log)"
  for _ in $(seq 1 60); do
    if sinfo -h -o '%T' 2> /dev/null | grep -qx idle; then
      echo "slurm-local: node $host idle ($cpus CPUs, partition local)"
      return 0
    fi
    sleep 1
  done
  sinfo >&2 || true
  tail -5 "$state/slurmctld.log" "$state/slurmd.log" >&2 || true
  fail "the node did not become idle within 60 s"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  *) fail "usage: $0 start|stop" ;;
esac
