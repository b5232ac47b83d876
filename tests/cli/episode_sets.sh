#!/usr/bin/env bash
# Episode sets over several scenes, run from anywhere: gen-episodes takes
# --scene repeatedly and --scenes FILE into one set; a scene file is stored
# relative to the set, so the set runs from another working directory;
# sim.episodes takes several sets; the oracle reaches every goal; topdown
# accepts the episode's scene however its path is spelt.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/project/maps" "$T/elsewhere"
cp "$ROOT"/tests/sim/data/small_map.{yaml,pgm} "$T/project/maps/"
cd "$T/project"
"$F" gen-episodes --scene maps/small_map.yaml --scene gen:test/0 --per-category 2 --out sets/a > /dev/null 2>&1
printf '# one scene per line\nmaps/small_map.yaml\n' > scenes.txt
"$F" gen-episodes --scenes scenes.txt --per-category 1 --seed 3 --out sets/b > /dev/null 2>&1
# Both scenes went into set a, the map by its path relative to the set.
ids=$(for f in sets/a/*.json.gz; do gzip -dc "$f"; done | grep -o '"scene_id":"[^"]*"' | sort -u)
grep -q '"scene_id":"../../maps/small_map.yaml"' <<< "$ids" || { echo "map scene id: $ids"; exit 1; }
grep -q '"scene_id":"data/scene_datasets/feudalnav/test_0.glb"' <<< "$ids" || { echo "house scene id: $ids"; exit 1; }
n_a=$(for f in sets/a/*.json.gz; do gzip -dc "$f"; done | grep -o '"episode_id"' | wc -l)
n_b=$(for f in sets/b/*.json.gz; do gzip -dc "$f"; done | grep -o '"episode_id"' | wc -l)
[ "$n_a" -eq 12 ] || { echo "set a has $n_a episodes, not 12"; exit 1; }

# A scene with nothing to walk on (one wall, no floor): an error naming it, and no files.
printf 'v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4\n' > maps/wall.obj
if "$F" gen-episodes --scene maps/wall.obj --per-category 1 --out sets/none > out 2> err; then
  echo "gen-episodes made a set from a wall"; cat out err; exit 1
fi
grep -q "no episode could be made from maps/wall.obj: no cell is navigable" err || { cat err; exit 1; }
[ ! -e sets/none ] || { echo "gen-episodes wrote sets/none"; ls -R sets/none; exit 1; }
# The small map holds no hard episode (its rooms are under 5 m apart): a warning per short category.
"$F" gen-episodes --scene maps/small_map.yaml --per-category 1 --out sets/short > /dev/null 2> err || { cat err; exit 1; }
grep -q "gen-episodes: warning: straight_hard has 0 of the 1 episodes asked for" err || { cat err; exit 1; }

# From another directory, both sets at once: every episode runs, and the oracle reaches every goal.
cd "$T/elsewhere"
total=$((n_a + n_b))
"$F" run "$ROOT/graphs/baselines/oracle.yaml" --set sim.episodes="$T/project/sets/a,$T/project/sets/b" \
  --set sim.width=64 --set sim.height=48 --episodes "$total" --out r.jsonl --quiet > /dev/null 2>&1 \
  || { cat r.jsonl; exit 1; }
[ "$(grep -c '"status":"ok"' r.jsonl)" -eq "$total" ] || { cat r.jsonl; exit 1; }
[ "$(grep -c '"success":1' r.jsonl)" -eq "$total" ] || { echo "the oracle missed a goal"; cat r.jsonl; exit 1; }

# topdown: the scene named by another spelling of the same file is the episode's scene.
ep=""
for g in "$T"/project/sets/b/*.json.gz; do
  if gzip -dc "$g" | grep -q '"episode_id":"0"'; then ep=$g; break; fi
done
[ -n "$ep" ] || { echo "set b has no episode 0"; exit 1; }
"$F" topdown "$T/project/maps/../maps/./small_map.yaml" --episodes "$ep" --episode 0 --out top.png > /dev/null 2> err \
  || { cat err; exit 1; }
[ -s top.png ]
# A different scene is still refused.
if "$F" topdown gen:test/1 --episodes "$ep" --episode 0 --out top2.png > /dev/null 2> err; then
  echo "topdown drew an episode on another scene"; exit 1
fi
grep -q "is in scene" err || { cat err; exit 1; }

# render without --position on a plan whose centre is deep inside an obstacle (more than 3 m from
# any free spot): it stands on the largest island instead of giving up.
awk 'BEGIN { print "P2"; print "200 200"; print "255";
  for (y = 0; y < 200; y++) { row = "";
    for (x = 0; x < 200; x++) {
      wall = x == 0 || y == 0 || x == 199 || y == 199 || (x >= 30 && x < 170 && y >= 30 && y < 170);
      row = row (wall ? "0 " : "254 ") }
    print row } }' > block.pgm
printf 'image: block.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' > block.yaml
"$F" render block.yaml --width 64 --height 48 --out view > render.txt 2> err || { cat err; exit 1; }
[ -s view_rgb.png ] || { echo "no view rendered"; exit 1; }
grep -q "^pose " render.txt
# --spread-from: a small set thinned from a large one reaches every house and is a subset of it.
"$F" gen-episodes --split test --houses 4 --per-category 12 --out "$T/large" > /dev/null 2>&1
"$F" gen-episodes --split test --houses 4 --per-category 2 --spread-from 12 --out "$T/small" > /dev/null 2>&1
python3 - "$T" <<'PY'
import glob, gzip, json, sys
t = sys.argv[1]
def load(d):
    return {f.split("/")[-1]: json.load(gzip.open(f))["episodes"] for f in glob.glob(d + "/*.json.gz")}
small, large = load(t + "/small"), load(t + "/large")
key = lambda e: (e["scene_id"], tuple(e["start_position"]), tuple(e["goals"][0]["position"]))
houses = {e["scene_id"] for eps in small.values() for e in eps}
assert sum(map(len, small.values())) == 12, "not 2 per category"
assert len(houses) == 4, f"a thinned set of 12 covers {len(houses)} of the 4 houses"
for name, eps in small.items():
    pos = [[key(x) for x in large[name]].index(key(e)) for e in eps]  # ValueError: not in the large set
    assert pos == sorted(pos), f"{name}: not in the large set's order"
PY
echo "episode sets: $n_a + $n_b episodes over 2 scenes, run from another directory, oracle $total/$total; $(head -1 render.txt)"
