#!/usr/bin/env bash
# `feudalnav bench` adds its trajectory logger to whatever graph it is given:
# here a user's graph of exactly four actors, the size at which adding a fifth
# once moved the graph's actor list under bench's feet (a dangling reference
# that ASan reports and that made bench fail with std::bad_alloc). Its run is
# recorded (--record) and the recording replays.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
"$F" gen-episodes --split test --per-category 1 --houses 1 --out "$T/ep" > /dev/null 2>&1
cat > "$T/four.yaml" <<'YAML'
name: four
max_ticks: 60
actors:
  sim:     {type: ImageGoalSim, params: {width: 160, height: 120, max_actions: 50}}
  matcher: {type: GoalMatcher, params: {locate: true}}
  agent:   {type: DepthExplorer}
  judge:   {type: ImageGoalJudge}
connect:
  - sim.rgb -> matcher.rgb
  - sim.depth -> [matcher.depth, agent.depth]
  - sim.goal -> matcher.goal
  - {from: agent.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
YAML
cat > "$T/bench.yaml" <<YAML
name: four
episodes: {dir: $T/ep, per_category: 1}
out: $T/out
graphs:
  - {file: $T/four.yaml}
YAML
"$F" bench "$T/bench.yaml" --maps 1 --threads 1 --quiet --record > /dev/null 2> "$T/err" || { cat "$T/err"; exit 1; }
[ "$(wc -l < "$T/out/results.jsonl")" -eq 6 ] && ls "$T"/out/maps/four/episode-0*.png > /dev/null
# --record: the graph's run as MCAP; it replays the simulator with the same scores.
"$F" run "$T/four.yaml" --episodes 6 --set sim.episodes="$T/ep" --replay "$T/out/recordings/four.mcap" --replace sim \
  --out "$T/replayed.jsonl" --quiet > /dev/null 2>&1 || { echo "the bench recording did not replay"; exit 1; }
scores() { python3 -c "
import json, sys
for r in sorted((json.loads(l) for l in open(sys.argv[1])), key=lambda r: r['episode']):
    print(r['episode'], float(r['numbers']['success']), round(float(r['numbers']['path_length']), 4))" "$1"; }
[ "$(scores "$T/out/results.jsonl" | wc -l)" -eq 6 ]
diff <(scores "$T/out/results.jsonl") <(scores "$T/replayed.jsonl") || { echo "replayed scores differ"; cat "$T/replayed.jsonl"; exit 1; }
echo "cli bench any graph: ok"
