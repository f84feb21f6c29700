#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, for the `slurm` tests and for trying
# `sdnav reproduce --scheduler slurm` out (docs/cluster.md):
#   bash tools/slurm/local_cluster.sh start    install slurm-wlm + munge if missing, write the config, start
#                                              munged, slurmctld and slurmd; print the line to eval
#   bash tools/slurm/local_cluster.sh status   say whether our daemons run and the node is idle
#   bash tools/slurm/local_cluster.sh env      print `export SLURM_CONF=...` for the client commands
#   bash tools/slurm/local_cluster.sh stop     end exactly the daemons `start` started (by their pid files)
# Everything lives in $SDNAV_SLURM_DIR (default /tmp/sdnav-slurm): the config, the munge key and socket,
# state, spool, logs and pid files, so nothing of a system Slurm or munge is touched. The client commands
# find the cluster through SLURM_CONF. Accounting: Debian 12's Slurm 22.05 keeps job history only in
# slurmdbd (which needs a MySQL server) or in the job-completion log; we use the latter
# (jobcomp/filetxt), which `sacct --completion` reads. Must run as root (slurmd starts jobs as their user).
set -euo pipefail

dir=${SDNAV_SLURM_DIR:-/tmp/sdnav-slurm}
conf=$dir/slurm.conf
ctld_port=${SDNAV_SLURM_PORT:-6917}  # not Slurm's default 6817, so a system cluster on this host is left alone
daemons=(munged slurmctld slurmd)

die() { echo "local_cluster: $*" >&2; exit 1; }

pid_of() {  # the pid in our pid file if that process still runs, else nothing
  local f=$dir/$1.pid pid
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  if [ -d "/proc/$pid" ] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ]; then echo "$pid"; fi
}

install_packages() {
  local p missing=()
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  [ "$(id -u)" -eq 0 ] || die "needs ${missing[*]} installed (run as root to install them)"
  echo "local_cluster: installing ${missing[*]}" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

write_config() {
  mkdir -p "$dir"/{state,spool,log}
  chmod 0700 "$dir"
  [ -s "$dir/munge.key" ] || mungekey --create --keyfile="$dir/munge.key"
  chmod 0600 "$dir/munge.key"
  local cpus mem_mb
  cpus=$(nproc)
  mem_mb=$(( $(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))  # leave the OS its share
  cat > "$conf.new" <<CONF
# Written by tools/slurm/local_cluster.sh: one node (this machine), one partition.
ClusterName=sdnav-local
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Start the next array task as soon as one ends (the defaults wait seconds, long beside a tiny task).
SchedulerParameters=kill_invalid_depend,batch_sched_delay=0,sched_min_interval=0,default_queue_depth=1000
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.txt
MinJobAge=600
KillWait=30
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  mv "$conf.new" "$conf"
}

wait_for_node() {  # slurmd registered and the node can take jobs
  local i state
  for i in $(seq 1 60); do
    state=$(SLURM_CONF=$conf sinfo -h -n localhost -o '%T' 2>/dev/null || true)
    case "$state" in idle*|mixed*|allocated*) return 0 ;; esac
    sleep 0.5
  done
  die "node did not come up (sinfo says '${state:-nothing}'); see $dir/log/slurmctld.log and $dir/log/slurmd.log"
}

start() {
  [ "$(id -u)" -eq 0 ] || die "must run as root (slurmd runs jobs as their submitting user)"
  install_packages
  if [ -n "$(pid_of munged)" ] && [ -n "$(pid_of slurmctld)" ] && [ -n "$(pid_of slurmd)" ]; then
    wait_for_node
    echo "export SLURM_CONF=$conf"
    return 0
  fi
  write_config
  if [ -z "$(pid_of munged)" ]; then
    munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
      --log-file="$dir/log/munged.log" --seed-file="$dir/munged.seed" \
      || die "munged did not start; see $dir/log/munged.log"
  fi
  if [ -z "$(pid_of slurmctld)" ]; then
    SLURM_CONF=$conf slurmctld -f "$conf" || die "slurmctld did not start; see $dir/log/slurmctld.log"
  fi
  if [ -z "$(pid_of slurmd)" ]; then
    SLURM_CONF=$conf slurmd -f "$conf" -N localhost || die "slurmd did not start; see $dir/log/slurmd.log"
  fi
  wait_for_node
  echo "export SLURM_CONF=$conf"
}

stop() {
  local d pid i
  for d in slurmd slurmctld munged; do  # the reverse of start
    pid=$(pid_of "$d")
    [ -n "$pid" ] || continue
    kill -TERM "$pid"
    for i in $(seq 1 100); do [ -d "/proc/$pid" ] || break; sleep 0.1; done
    [ -d "/proc/$pid" ] && kill -KILL "$pid"
    rm -f "$dir/$d.pid"
  done
  return 0
}

status() {
  local d pid up=0
  for d in "${daemons[@]}"; do
    pid=$(pid_of "$d")
    if [ -n "$pid" ]; then echo "$d running (pid $pid)"; up=$((up + 1)); else echo "$d not running"; fi
  done
  [ "$up" -eq ${#daemons[@]} ] || return 1
  echo "node: $(SLURM_CONF=$conf sinfo -h -n localhost -o '%T %c CPUs %m MB' 2>&1)"
  echo "export SLURM_CONF=$conf"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "usage: bash tools/slurm/local_cluster.sh start|stop|status|env" >&2; exit 2 ;;
esac
