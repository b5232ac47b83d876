#!/usr/bin/env bash
# A tap in another process sees live messages and does not change results;
# a recording replays in place of an actor with identical results.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cat > "$T/cam.yaml" <<'YAML'
name: cli_tap_test
max_ticks: 200
actors:
  camera:   {type: FrameSource, params: {width: 64, height: 48, channels: 3, end_at: 120}}
  consumer: {type: FrameSink, params: {sleep_ms: 5}}
connect:
  - camera.frame -> consumer.frame
YAML
RUN="cli_tap_$$"
"$F" run "$T/cam.yaml" --episodes 3 --tap --digest --run-id "$RUN" --out "$T/tapped.jsonl" --quiet 2> /dev/null &
"$F" tap "$T/cam.yaml" camera.frame --run-id "$RUN" --count 3 --duration 20 --save "$T/png" > "$T/tap.txt"
wait
grep -q "64x48x3 u8" "$T/tap.txt"
ls "$T/png"/*.png > /dev/null
"$F" run "$T/cam.yaml" --episodes 3 --digest --out "$T/plain.jsonl" --quiet --record "$T/rec.fnrec" 2> /dev/null
strip() { sed 's/"wall_seconds":[0-9.]*//; s/"pipeline":[0-9]*//' "$1" | sort; }
diff <(strip "$T/tapped.jsonl") <(strip "$T/plain.jsonl")
"$F" run "$T/cam.yaml" --episodes 3 --seed 77 --digest --out "$T/replayed.jsonl" --quiet --replay "$T/rec.fnrec" --replace camera 2> /dev/null
diff <(strip "$T/plain.jsonl" | sed 's/"seed":[0-9]*//') <(strip "$T/replayed.jsonl" | sed 's/"seed":[0-9]*//; s/"end_reason":"recording ended"/"end_reason":"end_at"/')
# --duration alone: the messages seen during it make the exit code 0 (it said "no messages" and exited 1).
"$F" run "$T/cam.yaml" --episodes 1000 --tap --run-id "${RUN}_d" --out "$T/long.jsonl" --quiet 2> /dev/null & long=$!
"$F" tap "$T/cam.yaml" camera.frame --run-id "${RUN}_d" --duration 10 > "$T/dur.txt" 2> "$T/dur.err" || {
  kill $long; echo "tap --duration exited non-zero after messages:"; tail -3 "$T/dur.txt"; cat "$T/dur.err"; exit 1; }
kill $long; wait $long 2> /dev/null || true
grep -q "64x48x3 u8" "$T/dur.txt" && ! grep -q "no messages" "$T/dur.err"
echo "cli tap/record/replay: ok"
