#!/usr/bin/env bash
# `feudalnav bench` over shards: --shard I/N, SLURM array and Kubernetes
# indexed-Job variables each run their share; `bench --merge` joins the shards
# into the table of a one-host run, and refuses an incomplete or mixed set (another benchmark's
# shard, or shards of different feudalnav builds).
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
source "$(dirname "$0")/bench_common.sh"
make_bench_set "$T" 2
"$F" bench "$T/bench.yaml" --out "$T/one" --maps 3 --quiet > /dev/null 2>&1

# Three shards, each told its index a different way; default dirs OUT/shard-I-of-3.
"$F" bench "$T/bench.yaml" --shard 0/3 --maps 3 --quiet > /dev/null 2>&1
SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 "$F" bench "$T/bench.yaml" --maps 3 --quiet > /dev/null 2> "$T/slurm.log"
grep -q "shard 1/3 (SLURM_ARRAY_TASK_ID 5)" "$T/slurm.log" || { cat "$T/slurm.log"; exit 1; }
JOB_COMPLETION_INDEX=2 "$F" bench "$T/bench.yaml" --shard-count 3 --maps 3 --quiet > /dev/null 2>&1
for i in 0 1 2; do
  n=$(wc -l < "$T/out/shard-$i-of-3/results.jsonl")
  [ "$n" -eq 8 ] || { echo "shard $i ran $n episodes, not 8 (every third of 2 x 12)"; exit 1; }
done
# A shard's table covers its own episodes only.
grep -q '"episodes": 4' "$T/out/shard-0-of-3/table.json" || { echo "shard table is not per shard"; exit 1; }
grep -q "^# .*(shard 0 of 3: one episode in 3)" "$T/out/shard-0-of-3/table.md" || { echo "shard table does not say it is one"; head -1 "$T/out/shard-0-of-3/table.md"; exit 1; }

# An incomplete set is refused.
if "$F" bench --merge "$T/out/shard-0-of-3" "$T/out/shard-2-of-3" 2> "$T/err"; then echo "merged without shard 1"; exit 1; fi
grep -q "shard(s) 1 of 3 are missing" "$T/err" || { cat "$T/err"; exit 1; }

"$F" bench --merge "$T"/out/shard-*-of-3 > /dev/null 2> "$T/merge.log" || { cat "$T/merge.log"; exit 1; }
same_tables "$T/one" "$T/out"
# The oracle succeeds always: Wilson intervals of 2/2 per category and 12/12 overall.
grep -q "^| oracle † | 100.0 (34.2–100.0) | " "$T/out/table.md" && ! grep -q "^| explorer †" "$T/out/table.md" && grep -q "| 100.0 (75.8–100.0) | [0-9.]* ([0-9.]*–[0-9.]*) | 12 | 0 |$" "$T/out/table.md" \
  || { echo "oracle row is not 100 % with its Wilson intervals"; cat "$T/out/table.md"; exit 1; }
diff <(results_digest "$T/one/results.jsonl") <(results_digest "$T/out/results.jsonl") || { echo "merged results differ"; exit 1; }
for g in oracle explorer; do
  for e in 0-straight_easy 1-straight_medium 2-straight_hard; do
    [ -s "$T/out/maps/$g/episode-$e.png" ] || { echo "merge lacks the map of $g episode $e"; exit 1; }
  done
done

# A shard written by another feudalnav build (as a binary of changed code leaves it): resuming it
# says so and records both builds; the merge then refuses the mix, naming the shard, unless told
# the builds may mix.
python3 - "$T/out/shard-1-of-3/bench.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert len(j["builds"]) == 1, j.get("builds")
j["builds"] = ["0123456789abcdef"]
json.dump(j, open(sys.argv[1], "w"), indent=2)
PY
"$F" bench "$T/bench.yaml" --shard 1/3 --maps 3 --quiet > /dev/null 2> "$T/rebuilt.log" || { cat "$T/rebuilt.log"; exit 1; }
grep -q "was written by another feudalnav build (0123456789abcdef; this one is [0-9a-f]*)" "$T/rebuilt.log" ||
  { echo "no word of the other build"; cat "$T/rebuilt.log"; exit 1; }
if "$F" bench --merge "$T"/out/shard-*-of-3 --out "$T/mixed" 2> "$T/err"; then echo "merged shards of two builds"; exit 1; fi
grep -q "written by 2 different feudalnav builds (.*0123456789abcdef: $T/out/shard-1-of-3" "$T/err" || { cat "$T/err"; exit 1; }
"$F" bench --merge "$T"/out/shard-*-of-3 --out "$T/mixed" --allow-mixed-builds > /dev/null 2> "$T/err" || { cat "$T/err"; exit 1; }
same_tables "$T/one" "$T/mixed"

# A shard of another benchmark is refused.
sed -i 's/seed: 7/seed: 9/' "$T/bench.yaml"
"$F" bench "$T/bench.yaml" --shard 1/3 --out "$T/other" --quiet > /dev/null 2>&1
if "$F" bench --merge "$T/out/shard-0-of-3" "$T/other" "$T/out/shard-2-of-3" --out "$T/m2" 2> "$T/err"; then
  echo "merged shards of two benchmarks"; exit 1
fi
grep -q "is another benchmark than .* (differs in: seed)" "$T/err" || { cat "$T/err"; exit 1; }

# Bad shard requests are usage errors (exit 2).
set +e
"$F" bench "$T/bench.yaml" --shard 3/3 2> "$T/err"; [ $? -eq 2 ] || { echo "--shard 3/3 not exit 2"; exit 1; }
grep -q "shard 3 is not below the count 3" "$T/err" || { cat "$T/err"; exit 1; }
JOB_COMPLETION_INDEX=0 "$F" bench "$T/bench.yaml" 2> "$T/err"; [ $? -eq 2 ] || { echo "JOB_COMPLETION_INDEX without count not exit 2"; exit 1; }
grep -q "give the Job's completions as --shard-count" "$T/err" || { cat "$T/err"; exit 1; }
echo "cli bench shards: ok"
