#!/usr/bin/env bash
# Watching a run live changes nothing: a run with --foxglove and --monitor,
# watched by an independent Foxglove client (@foxglove/ws-protocol, decoding
# with the advertised IDL) and by the monitor page in headless Chromium, gives
# the same results, digests included, as a run nobody watched; so does a run
# with --tap watched by `feudalnav monitor` from another process.
# Skips without node (and its packages) or chromium.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd)
. "$ROOT/tests/cli/js_common.sh"
require_js playwright-core
[ -x "${CHROMIUM:-/usr/bin/chromium}" ] || { echo "chromium is not installed (tools/setup.sh installs it); skipped"; exit 77; }
strip() { sed 's/"wall_seconds":[0-9.]*//; s/"pipeline":[0-9]*//' "$1" | sort; }
url_in() {  # FILE PATTERN: waits for the server's address in a run's stderr
  for _ in $(seq 200); do grep -o "$2" "$1" 2> /dev/null && return 0; sleep 0.1; done
  echo "no address in $1"; cat "$1"; return 1
}

"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null 2>&1
"$F" init-model --kind encoder --variant rgb --width 8 --input-width 64 --input-height 48 --outputs 16 --out "$T/enc.pt" > /dev/null
"$F" init-model --variant rgbd_mpm --width 8 --input-width 64 --input-height 48 --out "$T/waynet.pt" > /dev/null
agent=(--set sim.episodes="$T/eps" --set sim.width=320 --set sim.height=240 --set sim.max_actions=400
       --set hlm.encoder="$T/enc.pt" --set hlm.map_width=64 --set hlm.map_height=48 --set mlm.model="$T/waynet.pt"
       --episodes 4 --digest --quiet)
G="$ROOT/graphs/feudalnav.yaml"
"$F" run "$G" "${agent[@]}" --out "$T/plain.jsonl" > /dev/null 2>&1

# 1. In the run's process: a Foxglove client and the page, both at once.
"$F" run "$G" "${agent[@]}" --out "$T/watched.jsonl" --foxglove 0 --monitor 127.0.0.1:0 > /dev/null 2> "$T/watched.err" &
run=$!
WS=$(url_in "$T/watched.err" "ws://127.0.0.1:[0-9]*")
URL=$(url_in "$T/watched.err" "http://127.0.0.1:[0-9]*/")
node "$JS/foxglove_check.mjs" "$WS" '^/p0/(sim/rgb|sim/rgb/image|sim/depth/image|sim/ground_truth|mlm/waypoint|views/observation|views/topdown)$' 60 3 > "$T/fox.json" &
fox=$!
node "$JS/monitor_check.mjs" "$URL" "$T/monitor.png" 60 > "$T/page.json" || { cat "$T/page.json"; exit 1; }
wait $fox
wait $run
[ "$(field 'd["errors"]' < "$T/fox.json")" = "[]" ] || { cat "$T/fox.json"; exit 1; }
for t in /p0/sim/rgb /p0/sim/rgb/image /p0/sim/depth/image /p0/sim/ground_truth /p0/mlm/waypoint /p0/views/observation /p0/views/topdown; do
  [ "$(field "d['topics']['$t']['count'] >= 3" < "$T/fox.json")" = True ] || { echo "too few on $t"; cat "$T/fox.json"; exit 1; }
done
[ "$(field 'd["topics"]["/p0/sim/rgb/image"]["first"]' < "$T/fox.json")" = "320x240 rgb8" ]
[ "$(field 'd["topics"]["/p0/sim/depth/image"]["first"]' < "$T/fox.json")" = "320x240 32FC1" ]
[ "$(field 'd["consoleErrors"]' < "$T/page.json")" = "[]" ] || { cat "$T/page.json"; exit 1; }
[ -s "$T/monitor.png" ]
grep -q "foxglove: [0-9]* messages sent" "$T/watched.err"
diff <(strip "$T/plain.jsonl") <(strip "$T/watched.jsonl")

# 2. From another process: `feudalnav monitor` beside a run started with --tap.
RUN="live_$$"
"$F" monitor "$G" "${agent[@]:0:16}" --run-id "$RUN" --listen 0 --duration 90 > /dev/null 2> "$T/monitor.err" &
mon=$!
URL=$(url_in "$T/monitor.err" "http://127.0.0.1:[0-9]*/")
"$F" run "$G" "${agent[@]}" --out "$T/tapped.jsonl" --tap --run-id "$RUN" > /dev/null 2>&1 &
run=$!
node "$JS/monitor_check.mjs" "$URL" "$T/monitor2.png" 60 > "$T/page2.json" || { cat "$T/page2.json"; cat "$T/monitor.err"; exit 1; }
wait $run
kill $mon; wait $mon 2> /dev/null || true
diff <(strip "$T/plain.jsonl") <(strip "$T/tapped.jsonl")
echo "cli live views: ok (foxglove $(field 'd["topics"]["/p0/sim/rgb"]["count"]' < "$T/fox.json") frames on /p0/sim/rgb; page $(field 'd["observation"]' < "$T/page.json") observations)"
