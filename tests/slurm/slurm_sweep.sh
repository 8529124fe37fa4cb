#!/usr/bin/env bash
# A real cluster sweep on one node: starts munge and a single-node Slurm (slurmctld + slurmd, as
# root, every file under SCRATCH), submits scripts/slurm/sweep.sbatch as a job array of 3 on a
# small grid, waits, merges with scripts/slurm/merge.sh, and checks that the merged table equals
# a single-machine run's. Exits 77 (skipped, with the reason) where Slurm cannot start.
# usage: slurm_sweep.sh APART SOURCE_DIR SCRATCH
set -euo pipefail
apart=$1 source=$2 scratch=$3
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "starting Slurm needs root"
for cmd in slurmctld slurmd sbatch sinfo munged munge; do
  command -v "$cmd" >/dev/null || skip "$cmd is not installed (apt-get install slurm-wlm munge)"
done
rm -rf "$scratch" && mkdir -p "$scratch"/{state,spool,log}
host=$(hostname -s)
pids=()
cleanup() {
  for f in "$scratch"/slurmd.pid "$scratch"/slurmctld.pid; do [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true; done
  [ -n "${munge_pid:-}" ] && kill "$munge_pid" 2>/dev/null || true
}
trap cleanup EXIT

# munge: a key of its own unless one is there; its own socket, so a running munged is left alone.
mkdir -p "$scratch/munge"
chown munge: "$scratch/munge" 2>/dev/null || true
key=/etc/munge/munge.key
if [ ! -s "$key" ]; then
  mkdir -p /etc/munge
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
  chown munge: "$key" && chmod 400 "$key"
fi
socket="$scratch/munge/munge.socket"
munged --force --socket="$socket" --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/log/munged.log" \
       --seed-file="$scratch/munge/seed" 2>"$scratch/log/munged.err" || skip "munged did not start: $(tail -n 2 "$scratch/log/munged.err")"
munge_pid=$(cat "$scratch/munge/munged.pid")
munge -S "$socket" -n | unmunge -S "$socket" >/dev/null || skip "munge does not work here"

memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
cat > "$scratch/slurm.conf" <<CONF
ClusterName=apart-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -f "$SLURM_CONF" 2>"$scratch/log/slurmctld.err" || skip "slurmctld did not start: $(tail -n 3 "$scratch/log/slurmctld.err")"
slurmd -f "$SLURM_CONF" 2>"$scratch/log/slurmd.err" || skip "slurmd did not start: $(tail -n 3 "$scratch/log/slurmd.err")"
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -qE "^idle" && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -qE "^idle" || skip "the Slurm node never became idle: $(tail -n 3 "$scratch/log/slurmctld.log" 2>/dev/null)"

# The sweep: a 2-dataset x 3-solver grid as an array of 3 tasks, then the single-machine run.
sed "s|OUTDIR|$scratch/single|; s|DATA|$source/datasets|g" "$source/tests/tools/configs/small.yaml" > "$scratch/small.yaml"
cd "$source"
sbatch --wait --array=1-3 --chdir="$source" --output="$scratch/log/task-%a.out" \
       scripts/slurm/sweep.sbatch "$scratch/small.yaml" "$scratch/sweep" "$apart" > "$scratch/sbatch.out"
for k in 1 2 3; do
  test "$(wc -l < "$scratch/sweep/shard-$k/small/runs.jsonl")" -eq 2 || { cat "$scratch/log/task-$k.out"; exit 1; }
done
bash scripts/slurm/merge.sh "$scratch/small.yaml" "$scratch/sweep" "$apart" > "$scratch/merged.md"
"$apart" run "$scratch/small.yaml" > /dev/null 2>&1
"$apart" table "$scratch/single/small/runs.jsonl" > "$scratch/single.md"
tail -n +2 "$scratch/merged.md" | diff - "$scratch/single.md"
for metric in steps proven_optimal nodes_expanded; do
  diff <("$apart" table "$scratch/sweep/small/runs.jsonl" --metric $metric) <("$apart" table "$scratch/single/small/runs.jsonl" --metric $metric)
done
echo "slurm: 3 array tasks ran 6 runs; the merged table equals the single-machine run's"
