#!/usr/bin/env bash
# A two-storey mesh (tests/sim/data/two_storeys.obj): topdown lists two floors
# and a roof; gen-episodes gives every floor its own episodes, each with start
# and goal on one storey; --floor picks one (by height, or the lowest); the
# simulator judges each episode on its storey's grid, so the oracle reaches
# every goal; render stands on the storey asked for. topdown --levels alone
# lists and writes no file.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
scene="$ROOT/tests/sim/data/two_storeys.obj"
"$F" topdown "$scene" --levels --out top.png > levels.txt 2> err || { cat err; exit 1; }
[ "$(grep -c '(a floor)' levels.txt)" -eq 2 ] || { echo "expected two floors:"; cat levels.txt; exit 1; }
grep -q '^ *2  *5.60 ' levels.txt || { echo "expected the roof as a third level:"; cat levels.txt; exit 1; }
# --levels alone is a question: it lists, and leaves no topdown.png in the working directory.
"$F" topdown "$scene" --levels > levels2.txt 2> err || { cat err; exit 1; }
[ ! -e topdown.png ] || { echo "topdown --levels wrote topdown.png"; exit 1; }
grep -q '(a floor)' levels2.txt || { echo "topdown --levels listed nothing:"; cat levels2.txt; exit 1; }

# Heights of the starts and goals (the middle number of each position), one per line.
heights() { for f in "$1"/*.json.gz; do gzip -dc "$f"; done | grep -o '"\(start_\)\{0,1\}position":\[[^]]*\]' |
  awk -F'[][,]' '{ printf "%.2f\n", $3 }'; }
"$F" gen-episodes --scene "$scene" --per-category 4 --out both > /dev/null 2> err || { cat err; exit 1; }
grep -q "storey at 2.80 m" err || { echo "no episodes upstairs:"; cat err; exit 1; }
hb=$(heights both)
[ "$(grep -vc '^-\{0,1\}0.00$\|^2.80$' <<< "$hb")" -eq 0 ] || { echo "positions between the floors:"; sort -u <<< "$hb"; exit 1; }
# Start and goal of each episode on one storey: the heights come in pairs (goal first, then start).
grep -q '^-\{0,1\}0.00$' <<< "$hb" && grep -q '^2.80$' <<< "$hb" || { echo "not both storeys:"; sort -u <<< "$hb"; exit 1; }
paste - - <<< "$hb" | awk '$1 != $2 { bad++ } END { exit bad > 0 }' || { echo "an episode spans two storeys"; exit 1; }
n=$(($(wc -l <<< "$hb") / 2))

"$F" gen-episodes --scene "$scene" --per-category 2 --floor 3 --out upper > /dev/null 2> err || { cat err; exit 1; }
[ "$(heights upper | sort -u)" = "2.80" ] || { echo "--floor 3 left the upper storey"; heights upper | sort -u; exit 1; }
"$F" gen-episodes --scene "$scene" --per-category 2 --floor lowest --out lower > /dev/null 2> err || { cat err; exit 1; }
[ "$(heights lower | sort -u | tr -d -)" = "0.00" ] || { echo "--floor lowest left the ground"; heights lower | sort -u; exit 1; }

"$F" run "$ROOT/graphs/baselines/oracle.yaml" --set sim.episodes=both --set sim.width=64 --set sim.height=48 \
  --episodes "$n" --out r.jsonl --quiet > /dev/null 2> err || { cat err r.jsonl; exit 1; }
[ "$(grep -c '"success":1' r.jsonl)" -eq "$n" ] || { echo "the oracle missed a goal"; cat r.jsonl; exit 1; }

"$F" render "$scene" --floor-level 2.8 --width 64 --height 48 --out up > render.txt 2> err || { cat err; exit 1; }
grep -q '^pose [^,]*,2.8,' render.txt || { echo "render did not stand upstairs:"; cat render.txt; exit 1; }
echo "two storeys: $n episodes on their floors, oracle $n/$n; $(head -1 render.txt)"
