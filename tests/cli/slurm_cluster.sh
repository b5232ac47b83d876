#!/usr/bin/env bash
# A real one-node Slurm cluster (Debian's slurm-wlm and munge), started here
# with a generated slurm.conf and munge key, its daemons in the foreground
# under this script and stopped at the end. tools/slurm/submit.sh runs a bench
# config as a job array and a merge job; the merged table is byte-identical to
# a one-host run's; a task cancelled with scancel and submitted again resumes
# without losing or doubling an episode; a task that fails makes the merge job
# refuse, naming the shard.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd); T=$(mktemp -d)
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel; do
  command -v "$tool" > /dev/null || { echo "no $tool: install slurm-wlm and munge (tools/setup.sh does)"; exit 1; }
done
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  [ -f "$T/munge/munged.pid" ] && kill "$(cat "$T/munge/munged.pid")" 2> /dev/null || true
  wait 2> /dev/null || true
  rm -rf "$T"
}
trap cleanup EXIT
source "$(dirname "$0")/bench_common.sh"

# --- the cluster -------------------------------------------------------------------------------
mkdir -p "$T/munge" "$T/state" "$T/spool"; chmod 700 "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" > /dev/null; chmod 400 "$T/munge/munge.key"
munged --force --socket="$T/munge/sock" --key-file="$T/munge/munge.key" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed"
read -r p1 p2 < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname)
cat > "$T/slurm.conf" <<CONF
ClusterName=feudalnav-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$p1
SlurmdPort=$p2
AuthType=auth/munge
AuthInfo=socket=$T/munge/sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -f "$SLURM_CONF" > "$T/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$T/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 120); do
  [ "$(sinfo -h -o %T 2> /dev/null)" = idle ] && break
  sleep 0.5
done
[ "$(sinfo -h -o %T 2> /dev/null)" = idle ] || { echo "the node did not come up"; tail "$T"/slurm*.log "$T"/*.out; exit 1; }

# The state of job ID (COMPLETED, FAILED, ...), once it has ended (at most 600 s).
job_end() {
  local state
  for _ in $(seq 1200); do
    state=$(scontrol show job "$1" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2)
    case "$state" in PENDING|RUNNING|CONFIGURING|COMPLETING|"") sleep 0.5 ;; *) echo "$state"; return ;; esac
  done
  echo TIMEOUT
}

cd "$T"
mkdir "$T/bin"; ln -s "$F" "$T/bin/feudalnav"
export FEUDALNAV=$T/bin/feudalnav
SUBMIT=$ROOT/tools/slurm/submit.sh
make_bench_set "$T" 2

# --- 1. three shards and a merge: the one-host table, byte for byte --------------------------------
"$F" bench bench.yaml --out one --quiet > /dev/null 2>&1
read -r _ array _ merge < <("$SUBMIT" bench.yaml cluster 3)
[ "$(job_end "$merge")" = COMPLETED ] || { echo "merge job $merge did not complete"; cat cluster/slurm-*.log; exit 1; }
for i in 0 1 2; do [ -s "cluster/shard-$i-of-3/results.jsonl" ] || { echo "shard $i has no results"; exit 1; }; done
same_tables one cluster
diff <(results_digest one/results.jsonl) <(results_digest cluster/results.jsonl) || { echo "merged results differ"; exit 1; }

# --- 2. a task cancelled midway and submitted again resumes ---------------------------------------
sed -e 's/sim.width: 160, sim.height: 120/sim.width: 480, sim.height: 360/' -e "s|out: .*|out: $T/slow|" bench.yaml > slow.yaml
read -r _ array _ merge < <(SHARDS=0 "$SUBMIT" slow.yaml slow 2)
for _ in $(seq 600); do [ -s slow/shard-0-of-2/results.jsonl ] && break; sleep 0.2; done
scancel "$array"; scancel "$merge" 2> /dev/null || true
state=$(job_end "${array}_0"); [ "$state" = CANCELLED ] || { echo "task state $state after scancel"; exit 1; }
before=$(wc -l < slow/shard-0-of-2/results.jsonl)
[ "$before" -ge 1 ] && [ "$before" -lt 12 ] || { echo "the cancelled task had $before of 12 results"; exit 1; }
head -n "$before" slow/shard-0-of-2/results.jsonl > kept.jsonl
read -r _ array _ merge < <("$SUBMIT" slow.yaml slow 2)
[ "$(job_end "$merge")" = COMPLETED ] || { echo "the merge after the resubmission failed"; cat slow/slurm-*.log; exit 1; }
cmp <(head -n "$before" slow/shard-0-of-2/results.jsonl) kept.jsonl || { echo "the resumed task rewrote finished results"; exit 1; }
# Every (graph, episode) once: 2 graphs x 12 episodes.
pairs=$(/usr/bin/python3 -c '
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    print(r["graph"], r["episode"])' slow/results.jsonl | sort)
[ "$(wc -l <<< "$pairs")" -eq 24 ] && [ "$(uniq <<< "$pairs" | wc -l)" -eq 24 ] \
  || { echo "merged results are not each episode once:"; uniq -c <<< "$pairs" | head; exit 1; }

# --- 3. a task that fails: the merge job refuses and names its shard ------------------------------
mkdir -p bad/shard-1-of-3; cp slow/shard-0-of-2/bench.json bad/shard-1-of-3/  # another benchmark's
read -r _ array _ merge < <("$SUBMIT" bench.yaml bad 3)
[ "$(job_end "$merge")" = FAILED ] || { echo "the merge job did not fail"; cat bad/slurm-*.log; exit 1; }
grep -q "holds results of another benchmark" "bad/slurm-${array}_1.log" || { echo "task 1's log:"; cat "bad/slurm-${array}_1.log"; exit 1; }
grep -q "bad/shard-1-of-3" bad/slurm-merge-"$merge".log || { echo "the merge's log:"; cat bad/slurm-merge-"$merge".log; exit 1; }
[ ! -e bad/table.md ] || { echo "a table was merged without shard 1"; exit 1; }
echo "cli slurm cluster: ok"
