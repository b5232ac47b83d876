#!/bin/bash
#SBATCH --job-name=feudalnav-bench
#SBATCH --cpus-per-task=2
# One shard of a bench config, as one task of a Slurm job array: task I runs
# episodes I, I+N, I+2N, ... of every graph into OUT/shard-I-of-N/ (OUT on a
# filesystem every node sees). A task that is killed or fails resumes when it
# is submitted again: finished episodes are in its results.jsonl.
# Usage (tools/slurm/submit.sh does this):
#   sbatch --array=0-$((N-1)) tools/slurm/bench.sbatch CONFIG OUT N [BENCH OPTIONS...]
#   FEUDALNAV=path  the binary (default build/tools/feudalnav, from the submit directory)
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: sbatch --array=... $0 CONFIG OUT N [BENCH OPTIONS...]" >&2; exit 2; }
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "$0: not a task of a job array (submit with --array)" >&2; exit 2; }
config=$1 out=$2 n=$3
shift 3
cd "${SLURM_SUBMIT_DIR:-.}"
# The shard is the task's own id, not its place in this submission: a resubmitted task (--array=I) runs
# shard I, where SLURM_ARRAY_TASK_MIN and _COUNT describe the resubmission.
i=$SLURM_ARRAY_TASK_ID
exec "${FEUDALNAV:-build/tools/feudalnav}" bench "$config" --out "$out/shard-$i-of-$n" --shard "$i/$n" --quiet "$@"
