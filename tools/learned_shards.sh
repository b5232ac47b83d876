#!/usr/bin/env bash
# The >= 100-per-category table (docs/RESULTS.md) in shards, one after another:
# `feudalnav bench configs/learned.yaml --shard I/N --maps 0` for I = FIRST .. N-1.
# Each shard resumes what an earlier, interrupted run of it finished, so the
# same command goes on where the last one stopped, in this session or a later
# one; a finished shard takes seconds. Each shard's results.jsonl is kept in git
# (.gitignore), so that a new checkout resumes it too. When every shard is done
# it merges them into results/learned-100/table.{md,csv,json}.
# A shard holds every N-th episode; episodes cycle through the six categories,
# so with N = 10 an even shard holds three categories and an odd one the other
# three: tables of finished shards are balanced after shards 0 and 1, 2 and 3, ...
# The job is long (about 7200 episodes; docs/RESULTS.md gives the rate), so it
# runs at nice 10 by default: the machine stays usable beside it. A shard with
# failed episodes does not stop the others; run the script again to retry them.
# Usage: tools/learned_shards.sh [FIRST (default 0)] [N (default 10)]
#   FEUDALNAV=path  the binary, relative to the repository root (default build/tools/feudalnav)
#   NICE=0          run at normal priority
#   CONFIG=file     another config's table in the same way (default configs/learned.yaml),
#                   merged into its out: directory (configs/new_weights.yaml: results/new-weights-100)
#   MERGE_FLAGS=... given to the merge (--allow-mixed-builds: shards run by several builds)
set -euo pipefail
cd "$(dirname "$0")/.."
F=${FEUDALNAV:-build/tools/feudalnav}
CONFIG=${CONFIG:-configs/learned.yaml}
FIRST=${1:-0}; N=${2:-10}
[[ $FIRST =~ ^[0-9]+$ && $N =~ ^[1-9][0-9]*$ && $FIRST -lt $N ]] || { echo "usage: $0 [FIRST] [N], 0 <= FIRST < N" >&2; exit 2; }
[ -f "$CONFIG" ] || { echo "learned_shards: no config $CONFIG" >&2; exit 1; }
# The merged table goes to the config's out: directory, with {n} as its per_category.
per=$(sed -n 's/^ *per_category: *\([0-9]*\).*/\1/p' "$CONFIG" | head -1)
OUT=$(sed -n 's/^out: *//p' "$CONFIG" | head -1); OUT=${OUT//\{n\}/$per}
[ -n "$OUT" ] || { echo "learned_shards: $CONFIG has no out: line" >&2; exit 1; }
[ -x "$F" ] || { echo "learned_shards: no binary at $F (build first: tools/setup.sh)" >&2; exit 1; }
failed=()
for ((i = FIRST; i < N; i++)); do
  echo "learned_shards: $(date +%T) shard $i/$N"
  nice -n "${NICE:-10}" "$F" bench "$CONFIG" --shard "$i/$N" --maps 0 --quiet || failed+=("$i")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "learned_shards: shard(s) ${failed[*]} did not finish cleanly (see their results.jsonl); run again to retry" >&2
  exit 1
fi
dirs=()
for ((i = 0; i < N; i++)); do dirs+=("$OUT/shard-$i-of-$N"); done
"$F" bench --merge "${dirs[@]}" --out "$OUT" ${MERGE_FLAGS:-}
