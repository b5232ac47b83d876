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
# The walking surface only (--floor-band 0.2): a mesh without Floor names stands on every level
# surface, so a 0.8 m plateau is floor by default; with the band it is left out, and every
# episode starts and ends on the ground (the oracle, told the same band, reaches every goal).
cat > plateau.obj <<'OBJ'
v 0 0 0
v 6 0 0
v 6 0 6
v 0 0 6
f 1 4 3 2
v 2 0 2
v 4 0 2
v 4 0 4
v 2 0 4
v 2 0.8 2
v 4 0.8 2
v 4 0.8 4
v 2 0.8 4
f 9 12 11 10
f 5 6 10 9
f 6 7 11 10
f 7 8 12 11
f 8 5 9 12
OBJ
"$F" topdown plateau.obj --out p-default.png > top1.txt 2>&1 || { cat top1.txt; exit 1; }
"$F" topdown plateau.obj --out p-band.png --floor-band 0.2 > top2.txt 2>&1 || { cat top2.txt; exit 1; }
grep -q "navigable, 2 islands" top1.txt && grep -q "navigable, 1 island " top2.txt \
  || { echo "the band did not leave the plateau out:"; cat top1.txt top2.txt; exit 1; }
"$F" gen-episodes --scene plateau.obj --per-category 3 --floor-band 0.2 --out flat > /dev/null 2> gen.err || { cat gen.err; exit 1; }
high=$(/usr/bin/python3 -c '
import gzip, json, sys
for name in sys.argv[1:]:
    for e in json.load(gzip.open(name, "rt"))["episodes"]:
        for p in (e["start_position"], e["goals"][0]["position"]):
            if p[1] > 0.1: print(name, e["episode_id"], p)' flat/*.json.gz)
[ -z "$high" ] || { echo "episodes on the plateau: $high"; exit 1; }
m=$(for f in flat/*.json.gz; do gzip -dc "$f"; done | grep -o '"episode_id"' | wc -l)
"$F" run "$ROOT/graphs/baselines/oracle.yaml" --set sim.episodes=flat --set sim.floor_band=0.2 --set sim.width=64 \
  --set sim.height=48 --episodes "$m" --out flat.jsonl --quiet > /dev/null 2>&1 || { cat flat.jsonl; exit 1; }
[ "$(grep -c '"success":1' flat.jsonl)" -eq "$m" ] || { echo "the oracle missed a goal on the walking surface"; cat flat.jsonl; exit 1; }
echo "two storeys: $n episodes on their floors, oracle $n/$n; $(head -1 render.txt); the walking surface only: $m episodes on the ground"
