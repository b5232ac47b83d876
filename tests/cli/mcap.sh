#!/usr/bin/env bash
# `run --record` writes MCAP that an independent reader (Foxglove's @mcap/core
# and @foxglove/omgidl-serialization, under node) opens through its summary
# and decodes with the IDL stored in the file; a recording replays with
# identical results; a run killed mid-way leaves a file whose whole chunks
# stream back, and that --replay refuses by name. Skips without node.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd)
. "$ROOT/tests/cli/js_common.sh"
require_js @mcap/core
check() { node "$JS/mcap_check.mjs" "$@"; }

cat > "$T/cam.yaml" <<'YAML'
name: cli_mcap_test
max_ticks: 200
actors:
  camera:   {type: FrameSource, params: {width: 64, height: 48, channels: 3, end_at: 120}}
  consumer: {type: FrameSink}
connect:
  - camera.frame -> consumer.frame
YAML
strip() { sed 's/"wall_seconds":[0-9.]*//; s/"pipeline":[0-9]*//; s/"seed":[0-9]*//; s/"end_reason":"[a-z_ ]*"//' "$1" | sort; }

# 1. A closed recording: summary, statistics, chunk indexes, every message decoded.
"$F" run "$T/cam.yaml" --episodes 3 --digest --out "$T/plain.jsonl" --quiet --record "$T/rec.mcap" > /dev/null 2>&1
check "$T/rec.mcap" > "$T/check.json"
[ "$(field 'd["messages"]' < "$T/check.json")" = 363 ] || { cat "$T/check.json"; exit 1; }
[ "$(field 'd["compression"]' < "$T/check.json")" = "['zstd']" ]
[ "$(field 'd["topics"]["camera.frame"]["schema"]' < "$T/check.json")" = "fn::Image" ]
[ "$(field 'd["topics"]["camera.frame"]["episodes"]' < "$T/check.json")" = 3 ]
[ "$(field 'd["topics"]["camera.frame"]["first"]' < "$T/check.json")" = 64x48x3 ]

# 2. It replays in place of the camera with identical results (digests included).
"$F" run "$T/cam.yaml" --episodes 3 --seed 77 --digest --out "$T/replayed.jsonl" --quiet \
  --replay "$T/rec.mcap" --replace camera > /dev/null 2>&1
diff <(strip "$T/plain.jsonl") <(strip "$T/replayed.jsonl")

# 3. The agent's own types (GroundTruth, GoalMatch, Waypoint, Action) decode too.
"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null
"$F" init-model --kind encoder --variant rgb --width 8 --input-width 64 --input-height 48 --outputs 16 --out "$T/enc.pt" > /dev/null
"$F" init-model --variant rgbd_mpm --width 8 --input-width 64 --input-height 48 --out "$T/waynet.pt" > /dev/null
"$F" run "$ROOT/graphs/feudalnav.yaml" --episodes 1 --set sim.episodes="$T/eps" --set sim.width=160 --set sim.height=120 \
  --set sim.max_actions=12 --set hlm.encoder="$T/enc.pt" --set hlm.map_width=64 --set hlm.map_height=48 \
  --set mlm.model="$T/waynet.pt" --quiet --out "$T/agent.jsonl" --record "$T/agent.mcap" > /dev/null 2> "$T/agent.err" ||
  { cat "$T/agent.err"; exit 1; }
check "$T/agent.mcap" > "$T/agent.json"
for ch in sim.rgb sim.depth sim.goal sim.ground_truth matcher.match hlm.map mlm.waypoint worker.action; do
  [ "$(field "d['topics']['$ch']['count'] > 0" < "$T/agent.json")" = True ] || { echo "no $ch"; cat "$T/agent.json"; exit 1; }
done
[ "$(field 'd["topics"]["sim.ground_truth"]["schema"]' < "$T/agent.json")" = "fn::GroundTruth" ]
[ "$(field 'd["topics"]["sim.rgb"]["first"]' < "$T/agent.json")" = 160x120x3 ]

# 4. Killed mid-run: the whole chunks written so far stream back; --replay names the file.
sed 's/end_at: 120/end_at: 100000/; s/max_ticks: 200/max_ticks: 200000/; s/FrameSink}/FrameSink, params: {sleep_ms: 1}}/' \
  "$T/cam.yaml" > "$T/long.yaml"
"$F" run "$T/long.yaml" --episodes 1 --quiet --record "$T/killed.mcap" > /dev/null 2>&1 &
pid=$!
# Killed once chunks are on disk (a loaded machine may take a while to start it).
for _ in $(seq 300); do [ "$(stat -c %s "$T/killed.mcap" 2> /dev/null || echo 0)" -gt 100000 ] && break; sleep 0.1; done
sleep 1.5
kill -9 $pid; wait $pid 2> /dev/null || true
[ -f "$T/killed.mcap" ] || { echo "the run never wrote $T/killed.mcap"; exit 1; }
check "$T/killed.mcap" --stream > "$T/killed.json"
[ "$(field 'd["messages"] > 100' < "$T/killed.json")" = True ] || { cat "$T/killed.json"; exit 1; }
[ "$(field 'd["done"]' < "$T/killed.json")" = False ]
set +e
"$F" run "$T/cam.yaml" --episodes 1 --replay "$T/killed.mcap" --replace camera > "$T/replay.out" 2>&1
rc=$?
set -e
[ $rc -ne 0 ] && grep -q "$T/killed.mcap: ends" "$T/replay.out" || { echo "rc $rc"; cat "$T/replay.out"; exit 1; }
echo "cli mcap: ok ($(field 'd["messages"]' < "$T/killed.json") messages recovered from a killed run)"
