#!/usr/bin/env bash
# `feudalnav bench` resumes: a bench killed with kill -9 midway (and a torn
# last line in results.jsonl) loses no finished episode, runs each remaining
# one once, and ends with the same table as an uninterrupted run.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'kill -9 $PID 2>/dev/null || true; rm -rf "$T"' EXIT; PID=
source "$(dirname "$0")/bench_common.sh"
make_bench_set "$T" 3
TOTAL=36  # 2 graphs x 6 categories x 3

"$F" bench "$T/bench.yaml" --out "$T/full" --quiet --compare oracle,explorer > "$T/full.out"
# The claim oracle > explorer, tested on the same episodes, over the houses the episodes lie in.
grep -q "## Paired comparisons" "$T/full/table.md" && grep -q "## Success with a bootstrap over houses" "$T/full/table.md" ||
  { echo "table.md has no comparison or house bootstrap"; cat "$T/full/table.md"; exit 1; }
grep -qE "^  oracle vs explorer, all: \+[0-9.]+ \[" "$T/full.out" || { echo "no comparison line"; cat "$T/full.out"; exit 1; }
# The terminal gets a compact table (a row per graph, fits 100 columns); table.md has every column.
grep -qE '^oracle † +100\.0 \[[0-9]+, 100\] +100\.0' "$T/full.out" && grep -qF '| oracle † |' "$T/full/table.md" && grep -qE '^explorer ' "$T/full.out" ||
  { echo "no compact table row per graph:"; cat "$T/full.out"; exit 1; }
awk 'length($0) > 100 { bad = 1 } END { exit bad }' "$T/full.out" || { echo "a line of bench's table is over 100 columns"; cat "$T/full.out"; exit 1; }
grep -q "Straight easy Succ" "$T/full/table.md"
[ "$(wc -l < "$T/full/results.jsonl")" -eq $TOTAL ] || { echo "uninterrupted run: expected $TOTAL lines"; exit 1; }

"$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" --threads 1 --pipelines 1 > "$T/part.log" 2>&1 & PID=$!
until [ -f "$T/part/results.jsonl" ] && [ "$(wc -l < "$T/part/results.jsonl")" -ge 8 ]; do
  kill -0 $PID 2>/dev/null || { echo "bench ended before it could be killed"; cat "$T/part.log"; exit 1; }
  sleep 0.02
done
kill -9 $PID; wait $PID 2>/dev/null || true; PID=
DONE=$(wc -l < "$T/part/results.jsonl")
[ "$DONE" -lt $TOTAL ] || { echo "bench finished before the kill"; exit 1; }
[ ! -f "$T/part/table.json" ] || { echo "a killed run wrote a table"; exit 1; }
printf '{"category":"straight_easy","end_reason":"st' >> "$T/part/results.jsonl"  # a write cut by the kill

"$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" --threads 1 --pipelines 1 > /dev/null 2> "$T/resume.log"
grep -q "$((TOTAL - DONE)) to run, $DONE done before" "$T/resume.log" || { cat "$T/resume.log"; exit 1; }
[ "$(tail -c 1 "$T/part/results.jsonl" | od -An -c | tr -d ' ')" = '\n' ] || { echo "results.jsonl does not end a line"; exit 1; }
[ "$(wc -l < "$T/part/results.jsonl")" -eq $TOTAL ] || { echo "resumed run: expected $TOTAL lines"; exit 1; }
[ "$(grep -c '^{"category"' "$T/part/results.jsonl")" -eq $TOTAL ] || { echo "a torn line is left"; exit 1; }
diff <(results_digest "$T/full/results.jsonl") <(results_digest "$T/part/results.jsonl") || { echo "episode results differ"; exit 1; }
same_tables "$T/full" "$T/part"

# Once complete, the same command runs nothing and rewrites the same table.
"$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" > /dev/null 2> "$T/again.log"
grep -q "0 to run, $TOTAL done before" "$T/again.log" || { cat "$T/again.log"; exit 1; }
same_tables "$T/full" "$T/part"

# Maps asked for after the run: those episodes run again to draw them; their results stay as they were.
"$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" --maps 2 > /dev/null 2> "$T/maps.log"
grep -q "4 to run (4 again, to draw them), $TOTAL done before" "$T/maps.log" || { cat "$T/maps.log"; exit 1; }
[ "$(wc -l < "$T/part/results.jsonl")" -eq $TOTAL ] || { echo "drawing added result lines"; exit 1; }
for g in oracle explorer; do
  [ -s "$T/part/maps/$g/episode-1-straight_medium.png" ] || { echo "no map of $g episode 1"; exit 1; }
done
# The goal images of the mapped episodes, once for all graphs, at the agents' 640 x 480.
[ "$(ls "$T/part/goals" | wc -l)" -eq 2 ] || { echo "expected 2 goal images:"; ls "$T/part/goals"; exit 1; }
head -c 24 "$T/part/goals/episode-1-straight_medium.png" | od -An -tx1 | tr -d ' \n' | grep -q "00000280000001e0" ||
  { echo "the goal image is not 640 x 480"; exit 1; }
same_tables "$T/full" "$T/part"

# A changed benchmark does not resume into old results.
sed -i 's/seed: 7/seed: 8/' "$T/bench.yaml"
if "$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" > /dev/null 2> "$T/err"; then echo "resumed another benchmark"; exit 1; fi
grep -q "holds results of another benchmark (differs in: seed)" "$T/err" || { cat "$T/err"; exit 1; }

# A manifest from before the episode digest resumes, and gets the digest.
sed -i '/"episodes_digest"/d' "$T/part/bench.json"
sed -i 's/seed: 8/seed: 7/' "$T/bench.yaml"
"$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" > /dev/null 2> "$T/old.log" || { cat "$T/old.log"; exit 1; }
grep -q "has no episodes_digest" "$T/old.log" && grep -q '"episodes_digest"' "$T/part/bench.json" || { cat "$T/old.log"; exit 1; }

# Nor does another episode set in the same directory (made again, here from other houses).
rm -rf "$T/ep"
"$F" gen-episodes --split test --per-category 3 --houses 3 --out "$T/ep" > /dev/null 2>&1
if "$F" bench "$T/bench.yaml" --compare oracle,explorer --out "$T/part" > /dev/null 2> "$T/err"; then echo "resumed onto another episode set"; exit 1; fi
grep -q "holds results of another benchmark (differs in: episodes_digest)" "$T/err" || { cat "$T/err"; exit 1; }

# Nor do other weights under the same name: the files a graph's parameters name count by content.
"$F" init-model --kind encoder --variant rgb --out "$T/encoder.pt" > /dev/null
"$F" init-model --kind waynet --variant rgbd_mpm --out "$T/waynet.pt" > /dev/null
cat > "$T/weights.yaml" <<YAML
name: cli-weights
episodes: {dir: $T/ep, per_category: 1}
seed: 7
threads: 1
out: $T/wout
graphs:
  - {file: $ROOT/graphs/feudalnav.yaml, name: feudalnav,
     set: {hlm.encoder: $T/encoder.pt, mlm.model: $T/waynet.pt, sim.max_actions: 2, sim.width: 160, sim.height: 120}}
YAML
"$F" bench "$T/weights.yaml" --quiet > /dev/null 2> "$T/err" || { cat "$T/err"; exit 1; }
grep -q "\"$T/waynet.pt\": \"[0-9a-f]\{16\}\"" "$T/wout/bench.json" || { echo "bench.json lacks the weights' hash"; cat "$T/wout/bench.json"; exit 1; }
printf 'retrained' >> "$T/waynet.pt"
if "$F" bench "$T/weights.yaml" > /dev/null 2> "$T/err"; then echo "resumed with other weights"; exit 1; fi
grep -q "holds results of another benchmark (differs in: files)" "$T/err" || { cat "$T/err"; exit 1; }
echo "cli bench resume: ok"
