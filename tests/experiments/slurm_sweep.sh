#!/usr/bin/env bash
# ctest: a sweep as a 2-task Slurm array on a one-node cluster started here (Debian
# slurm-wlm and munge, no systemd: docs/design.md, "A one-node Slurm"), merged, gives the bytes
# of the unsharded run. The daemons are shut down at the end, also on failure. Skips
# (exit 77) without root or without Slurm. Usage: slurm_sweep.sh LKCALIB SOURCE_DIR CONFIG
set -euo pipefail
lkcalib=$(readlink -f "$1")
source_dir=$2
config=$(readlink -f "$3")
if [ "$(id -u)" -ne 0 ] || ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  echo "skipped: needs root, slurm-wlm and munge (scripts/setup installs them)"
  exit 77
fi
D=$(mktemp -d)
export SLURM_CONF=$D/slurm.conf
port=$((20000 + RANDOM % 20000))
cleanup() {
  scontrol shutdown > /dev/null 2>&1 || true
  for _ in $(seq 50); do pgrep -f "slurmctld|slurmd -N localhost" > /dev/null || break; sleep 0.1; done
  munged --socket="$D/munge/sock" --stop > /dev/null 2>&1 || true
  rm -rf "$D"
}
trap cleanup EXIT
mkdir -p "$D/munge" "$D/state" "$D/spool" "$D/log" "$D/out"
chmod 755 "$D/munge"
cat > "$SLURM_CONF" <<CONF
ClusterName=lkcalib-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge/sock
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=60
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
mungekey --create --keyfile="$D/munge/munge.key" --force > /dev/null 2>&1
chmod 600 "$D/munge/munge.key"
munged --force --socket="$D/munge/sock" --key-file="$D/munge/munge.key" \
  --pid-file="$D/munge/munged.pid" --log-file="$D/munge/munged.log" --seed-file="$D/munge/seed"
slurmctld -i
slurmd -N localhost
for _ in $(seq 300); do sinfo -h -o %T 2> /dev/null | grep -qx idle && break; sleep 0.1; done
sinfo -h -o %T | grep -qx idle || { echo "FAIL: the node did not come up"; cat "$D/log/"*; exit 1; }

cd "$D"
job=$(LKCALIB=$lkcalib sbatch --parsable --array=0-1 --export=ALL --output="$D/out/task-%a.out" \
      "$source_dir/scripts/slurm/sweep.sbatch" "$config" "$D/out")
for _ in $(seq 1800); do [ -z "$(squeue -h -j "$job" 2> /dev/null)" ] && break; sleep 0.2; done
status=0
for task in 0 1; do
  state=$(scontrol show job "${job}_$task" 2> /dev/null | grep -o 'JobState=[A-Z]*' | head -1)
  if [ "$state" != "JobState=COMPLETED" ]; then
    echo "FAIL: array task $task ended as '$state'"
    cat "$D/out/task-$task.out" 2> /dev/null || true
    status=1
  fi
done
[ $status -eq 0 ] || exit 1
"$lkcalib" sweep-merge --out "$D/merged" "$D/out/shard-0" "$D/out/shard-1" > /dev/null
"$lkcalib" sweep "$config" --out "$D/whole" --threads 2 > /dev/null 2>&1
for file in trials.csv summary.csv; do
  if ! cmp -s "$D/whole/$file" "$D/merged/$file"; then
    echo "FAIL: the Slurm array's merged $file differs from the unsharded run's"
    status=1
  fi
done
[ $status -eq 0 ] && echo "slurm: a 2-task array merged gives the unsharded run's bytes ($config)"
exit $status
