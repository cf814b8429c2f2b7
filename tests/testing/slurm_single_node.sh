#!/bin/bash
# A private single-node Slurm (munge, slurmctld, slurmd on 127.0.0.1) with every file in one folder, for the
# sweep test (../shared/notes/slurm_single_node.md). Nothing in /etc is touched.
#   slurm_single_node.sh start DIR   prints the reason and exits non-zero when Slurm cannot start here
#   slurm_single_node.sh stop DIR    stops the daemons by the pids they wrote
set -u
action=$1
S=$(realpath -m "$2")

stop() {
  for pid_file in "$S/slurmd.pid" "$S/slurmctld.pid" "$S/munge/munged.pid"; do
    if [ -f "$pid_file" ]; then
      pid=$(cat "$pid_file")
      kill "$pid" 2>/dev/null
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null
      rm -f "$pid_file"
    fi
  done
}

fail() {
  echo "slurm_single_node: $1" >&2
  for log in "$S/slurmctld.log" "$S/slurmd.log" "$S/munge/munged.log"; do
    [ -f "$log" ] && tail -n 5 "$log" >&2
  done
  stop
  exit 1
}

if [ "$action" = stop ]; then stop; exit 0; fi

for program in munged slurmctld slurmd sbatch sinfo; do
  command -v "$program" > /dev/null || fail "$program not found (scripts/install_deps.sh installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || fail "needs root (slurmd runs the tasks as their user)"
mkdir -p "$S/munge" "$S/state" "$S/spool" || fail "cannot create $S"
chmod 700 "$S/munge"
head -c 1024 /dev/urandom > "$S/munge/munge.key" && chmod 400 "$S/munge/munge.key"
munged --key-file="$S/munge/munge.key" --socket="$S/munge/munge.sock" --pid-file="$S/munge/munged.pid" \
  --log-file="$S/munge/munged.log" --seed-file="$S/munge/seed" --force || fail "munged did not start"

host=$(hostname -s)
cpus=$(nproc)
memory=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) - 1024 ))
# ports chosen from the folder name, so that two test folders do not collide
port=$(( 20000 + $(echo "$S" | cksum | cut -d' ' -f1) % 20000 ))
cat > "$S/slurm.conf" <<CONF
ClusterName=aprltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$S/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/slurmctld.log
SlurmdLogFile=$S/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SlurmUser=root
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$S/slurm.conf"
slurmctld -f "$S/slurm.conf" || fail "slurmctld did not start"
slurmd -f "$S/slurm.conf" || fail "slurmd did not start"
for _ in $(seq 60); do
  if sinfo -h -o %t 2>/dev/null | grep -q idle; then exit 0; fi
  sleep 0.5
done
fail "the node did not become idle within 30 s ($(sinfo -h -o %t 2>&1))"
