#!/usr/bin/env bash
# The cost of DDS Security on a deployed run: graphs/examples/camera_split.yaml
# with 640x480 RGB-D-sized frames (7 bytes a pixel: RGB8 + float32 depth,
# 2,150,400 B) from the camera group's process to the consumer group's, in
# lockstep, without security and with each data protection of
# `feudalnav security init` (none: authenticated and access-controlled only;
# sign; encrypt), interleaved ROUNDS times in one run so that machine noise
# hits all alike. Prints frames/s of each and its ratio to the plain run, and
# checks that every variant gives the same results.
#   usage: benchmarks/security_cost.sh [BUILD_DIR] [ROUNDS] [EPISODES]
set -euo pipefail
BUILD=${1:-build}
ROUNDS=${2:-3}
EPISODES=${3:-20}
F=$(cd "$BUILD/tools" && pwd)/feudalnav
G=$(pwd)/graphs/examples/camera_split.yaml
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for p in none sign encrypt; do "$F" security init "$T/$p" --graph "$G" --protection "$p" > /dev/null; done
checksums() { grep -o '"episode":[0-9]*\|"consumer.checksum":[0-9]*' "$1" | paste - - | sort -t: -k2 -n; }

one_run() {  # VARIANT: prints frames/s of the episodes (start-up and DDS Security's handshakes excluded)
  local v=$1 sec=() id="seccost$$_$1_$RANDOM"
  [ "$v" = plain ] || sec=(--security "$T/$v")
  "$F" run "$G" --group camera --run-id "$id" --episodes "$EPISODES" --set camera.channels=7 "${sec[@]}" \
    --out "$T/a.jsonl" --quiet > /dev/null 2>&1 &
  local pa=$!
  "$F" run "$G" --group consumer --run-id "$id" --episodes "$EPISODES" --set camera.channels=7 "${sec[@]}" \
    --out "$T/$v.jsonl" --quiet > /dev/null 2>&1
  wait $pa
  # Frames received over the busiest pipeline's episode time (pipelines run side by side).
  python3 - "$T/$v.jsonl" <<'PY'
import json, sys, collections
busy, frames = collections.Counter(), 0
for line in open(sys.argv[1]):
    r = json.loads(line)
    busy[r["pipeline"]] += r["wall_seconds"]
    frames += r["numbers"]["consumer.frames"]
print(f"{frames / max(busy.values()):.1f}")
PY
}

echo "round | plain | none | sign | encrypt   (frames/s of 2.15 MB; ratio to plain)"
for r in $(seq 1 "$ROUNDS"); do
  declare -A fps
  for v in plain none sign encrypt; do fps[$v]=$(one_run "$v"); done
  python3 -c "p=${fps[plain]}; n=${fps[none]}; s=${fps[sign]}; e=${fps[encrypt]}; print(f'$r | {p:.1f} | {n:.1f} ({n/p:.2f}) | {s:.1f} ({s/p:.2f}) | {e:.1f} ({e/p:.2f})')"
  for v in none sign encrypt; do
    [ "$(checksums "$T/$v.jsonl")" = "$(checksums "$T/plain.jsonl")" ] || { echo "results differ with $v"; exit 1; }
  done
done
echo "results identical across variants"
