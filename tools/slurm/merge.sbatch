#!/bin/bash
#SBATCH --job-name=feudalnav-merge
#SBATCH --cpus-per-task=1
# Joins the N shards of OUT (tools/slurm/bench.sbatch) into OUT/table.{md,csv,json}, the table of a
# one-host run. It refuses, naming them, shards that are missing or unfinished (a task that failed),
# and shards of another benchmark; fix and resubmit those tasks, then this job.
# Usage (tools/slurm/submit.sh does this):
#   sbatch --dependency=afterany:ARRAY_JOB tools/slurm/merge.sbatch OUT N
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: sbatch $0 OUT N" >&2; exit 2; }
out=$1 n=$2
cd "${SLURM_SUBMIT_DIR:-.}"
shards=()
for ((i = 0; i < n; i++)); do
  [ -d "$out/shard-$i-of-$n" ] && shards+=("$out/shard-$i-of-$n")
done
if [ ${#shards[@]} -eq 0 ]; then
  echo "merge: none of the $n shards is in $out (did every task fail? see their logs)" >&2
  exit 1
fi
exec "${FEUDALNAV:-build/tools/feudalnav}" bench --merge "${shards[@]}" --out "$out"
