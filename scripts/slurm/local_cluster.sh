#!/bin/bash
# A single-node Slurm (munged, slurmctld, slurmd from Debian's slurm-wlm and munge) with its
# configuration, state, logs and ports in DIR, for tests. As root.
#   scripts/slurm/local_cluster.sh start DIR   # prints SLURM_CONF=DIR/slurm.conf; exit 77 if it cannot run
#   scripts/slurm/local_cluster.sh stop DIR    # stops the three daemons by the PIDs it recorded
set -uo pipefail
cmd="${1:?start or stop}" dir="${2:?a folder}"
skip() { echo "local_cluster: cannot run here: $*" >&2; exit 77; }

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

stop() {
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
    rm -f "$f"
  done
}

if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$(id -u)" = 0 ] || skip "needs root (munged runs as the munge user, slurmd as root)"
for b in munged slurmctld slurmd sbatch squeue; do command -v "$b" >/dev/null || [ -x "/usr/sbin/$b" ] || skip "$b is not installed (apt-get install slurm-wlm munge)"; done
mkdir -p "$dir"/{state,spool,log,munge}
chmod 755 "$dir"
host=$(hostname -s)
chown munge:munge "$dir/munge" 2>/dev/null || skip "no munge user"
[ -f /etc/munge/munge.key ] || { mungekey -c >/dev/null 2>&1 || skip "no munge key"; }
su -s /bin/sh munge -c "/usr/sbin/munged --socket=$dir/munge/munge.socket --pid-file=$dir/munge/munged.pid --log-file=$dir/munge/munged.log --seed-file=$dir/munge/seed" \
  || skip "munged did not start ($(tail -1 "$dir/munge/munged.log" 2>/dev/null))"
for _ in $(seq 50); do [ -s "$dir/munge/munged.pid" ] && break; sleep 0.1; done
cp "$dir/munge/munged.pid" "$dir/munged.pid"
cat > "$dir/slurm.conf" <<CONF
ClusterName=facet
SlurmctldHost=$host
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmUser=root
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
/usr/sbin/slurmctld -f "$SLURM_CONF" || { stop; skip "slurmctld did not start ($(tail -1 "$dir/log/slurmctld.log" 2>/dev/null))"; }
/usr/sbin/slurmd -f "$SLURM_CONF" || { stop; skip "slurmd did not start ($(tail -1 "$dir/log/slurmd.log" 2>/dev/null))"; }
for _ in $(seq 300); do  # 60 s: a loaded machine (a parallel test run) is slow to register the node
  sinfo -h -o %T 2>/dev/null | grep -q idle && { echo "SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.2
done
reason="$(tail -2 "$dir/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
stop
skip "the node did not become idle within 60 s ($reason)"
