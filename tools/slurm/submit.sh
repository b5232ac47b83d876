#!/usr/bin/env bash
# A bench config over a Slurm cluster: a job array of N shard tasks
# (tools/slurm/bench.sbatch), then a merge job that runs when the array has
# ended (tools/slurm/merge.sbatch). Prints the two job ids.
# Usage: tools/slurm/submit.sh CONFIG OUT N [SBATCH OPTIONS...]
#   OUT         the results directory, on a filesystem every node sees
#   N           the shard count (the array's size)
#   SBATCH OPTIONS go to both jobs: --partition=P, --time=HH:MM:SS, --account=A ...
#   SHARDS=2,5  submit only these tasks (after fixing them), and the merge again
#   BENCH_ARGS="--per-category 1000"   more options for every shard's feudalnav bench
#   FEUDALNAV=path  the binary every node runs (default build/tools/feudalnav)
# Run from the repository root (or wherever CONFIG's relative paths start):
# the jobs run in the directory they were submitted from.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,13p' "$0" >&2; exit 2; }
config=$1 out=$2 n=$3
shift 3
[[ $n =~ ^[1-9][0-9]*$ ]] || { echo "submit: N must be a positive count, got '$n'" >&2; exit 2; }
[ -f "$config" ] || { echo "submit: no config $config" >&2; exit 2; }
command -v sbatch > /dev/null || { echo "submit: no sbatch on PATH (is this a Slurm login node?)" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"  # the jobs' logs go there
array=$(sbatch --parsable --array="${SHARDS:-0-$((n - 1))}" --output="$out/slurm-%A_%a.log" "$@" \
  "$here/bench.sbatch" "$config" "$out" "$n" ${BENCH_ARGS:-})
array=${array%%;*}
# afterany, not afterok: after a failed task the merge still runs, and says which shards are missing or
# unfinished; with afterok it would wait forever without a word.
merge=$(sbatch --parsable --dependency="afterany:$array" --output="$out/slurm-merge-%j.log" "$@" \
  "$here/merge.sbatch" "$out" "$n")
merge=${merge%%;*}
echo "array $array merge $merge"
