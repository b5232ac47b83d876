#!/usr/bin/env bash
# The >= 100-per-category table (docs/RESULTS.md) in shards, one after another:
# `feudalnav bench configs/learned.yaml --shard I/N` for I = FIRST .. N-1. Each
# shard resumes what an earlier, interrupted run of it finished, so the same
# command goes on where the last one stopped, in this session or a later one;
# a finished shard is skipped in a second. Each shard's results.jsonl is kept in
# git (.gitignore), so that a new checkout resumes it too. When every shard is
# done it merges them into results/learned-100/table.{md,csv,json}.
# The job is long (about 7200 episodes; docs/RESULTS.md gives the rate), so it
# runs at nice 10 by default: the machine stays usable beside it.
# Usage: bench/learned_shards.sh [FIRST (default 0)] [N (default 10)]
#   FEUDALNAV=path/to/feudalnav  the binary (default build/tools/feudalnav)
#   NICE=0                      run at normal priority
set -euo pipefail
cd "$(dirname "$0")/.."
F=${FEUDALNAV:-build/tools/feudalnav}
FIRST=${1:-0}; N=${2:-10}
[ -x "$F" ] || { echo "learned_shards: no binary at $F (build first: tools/setup.sh)" >&2; exit 1; }
for ((i = FIRST; i < N; i++)); do
  echo "learned_shards: $(date +%T) shard $i/$N"
  nice -n "${NICE:-10}" "$F" bench configs/learned.yaml --shard "$i/$N" --quiet
done
dirs=()
for ((i = 0; i < N; i++)); do dirs+=("results/learned-100/shard-$i-of-$N"); done
"$F" bench --merge "${dirs[@]}" --out results/learned-100
