#!/usr/bin/env bash
# A Gibson-style scene end to end: a house written as Habitat sees a Gibson scan
# (.glb, gravity along -Z, geometry only: no surface kinds, rooms or marks, with
# ceilings and furniture) loads, has one floor, gets NRNS episodes that all start
# and end on the floor, renders, and the oracle reaches every goal. A bad
# --floor is refused before any scene is loaded.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
"$F" gen-scenes --split test --first 1 --count 1 --gibson --out scans > /dev/null
scan=scans/test_1.glb
[ -s "$scan" ]
if grep -q feudalnav_up "$scan"; then echo "a Gibson-style file carries our Y-up mark"; exit 1; fi

"$F" topdown "$scan" --levels --out top.png > levels.txt 2> err || { cat err; exit 1; }
[ "$(grep -c '(a floor)' levels.txt)" -eq 1 ] || { echo "expected one floor:"; cat levels.txt; exit 1; }

"$F" gen-episodes --scene "$scan" --per-category 4 --out eps > /dev/null 2> err || { cat err; exit 1; }
# Every start and goal height (the middle number of each position) is on the floor, y = 0.
heights=$(for f in eps/*.json.gz; do gzip -dc "$f"; done | grep -o '"\(start_\)\{0,1\}position":\[[^]]*\]' |
  awk -F'[][,]' '{ print $3 }')
n=$(wc -l <<< "$heights")
[ "$n" -eq 48 ] || { echo "expected 24 starts and 24 goals, got $n positions"; exit 1; }
off=$(awk '$1 > 0.05 || $1 < -0.05' <<< "$heights" | wc -l)
[ "$off" -eq 0 ] || { echo "$off of $n positions are off the floor:"; awk '$1 > 0.05 || $1 < -0.05' <<< "$heights"; exit 1; }

"$F" render "$scan" --width 64 --height 48 --out view > render.txt 2> err || { cat err; exit 1; }
[ -s view_rgb.png ] && [ -s view_depth.png ]

"$F" run "$ROOT/graphs/baselines/oracle.yaml" --set sim.episodes=eps --set sim.width=64 --set sim.height=48 \
  --episodes 24 --out r.jsonl --quiet > /dev/null 2> err || { cat err r.jsonl; exit 1; }
[ "$(grep -c '"success":1' r.jsonl)" -eq 24 ] || { echo "the oracle missed a goal"; cat r.jsonl; exit 1; }

set +e
"$F" gen-episodes --scene "$scan" --floor upstairs --out bad > /dev/null 2> err; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "is not floors, all, lowest or a height" err || { echo "rc $rc"; cat err; exit 1; }
echo "Gibson-style scan: 1 floor, $((n / 2)) episodes on it, oracle 24/24; $(head -1 render.txt)"
