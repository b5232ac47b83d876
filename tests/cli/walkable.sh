#!/usr/bin/env bash
# Own scenes whose walls face into the solid (as many exported meshes do): a
# 8 x 4 m house of two 1.4 m rooms and a 0.9 m corridor, every wall box wound
# inward. With rays, topdown --check warns that the faces point into the solid
# (the rays fill the rooms); with --walkable recast it does not, the rooms and
# the corridor are navigable, gen-episodes makes episodes in them, and the
# oracle, judged on the same Recast grid (sim.walkable=recast), reaches every
# goal, and bench draws its map on that grid. A bad --walkable value is a usage error.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
# Boxes as OBJ faces, each quad clockwise seen from outside (its outward order reversed): normals point into the box.
python3 - > inward.obj <<'PY'
boxes = [  # (x0, z0, x1, z1): walls 0.1 m thick, 2.5 m high
    (0, 0, 8, 0.1), (0, 3.9, 8, 4), (0, 0, 0.1, 4), (7.9, 0, 8, 4),  # outside
    (0, 1.5, 6, 1.6), (0, 2.4, 6, 2.5),                              # the corridor's walls
]
n = 0
def v(x, y, z):
    global n
    print(f"v {x} {y} {z}"); n += 1
    return n
v(0, 0, 0); v(8, 0, 0); v(8, 0, 4); v(0, 0, 4)
print("f 1 4 3 2")  # the floor, facing up
for x0, z0, x1, z1 in boxes:
    c = [v(x, y, z) for y in (0, 2.5) for z in (z0, z1) for x in (x0, x1)]  # index = 4*y + 2*z + x
    for q in ((0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)):
        print("f " + " ".join(str(c[k]) for k in reversed(q)))
PY
"$F" topdown inward.obj --check > rays.txt 2> rays.err || { cat rays.err; exit 1; }
grep -q "point into the solid" rays.err || { echo "rays: no warning about inward faces"; cat rays.txt rays.err; exit 1; }
[ ! -e topdown.png ] || { echo "topdown --check wrote topdown.png"; exit 1; }
"$F" topdown inward.obj --check --walkable recast --out recast.png > recast.txt 2> recast.err || { cat recast.err; exit 1; }
! grep -q "warning" recast.err || { echo "recast: unexpected warnings"; cat recast.err; exit 1; }
# m2 navigable: Recast's well above the rays' (both printed by the rays check).
awk '/navigable/ { rays = $2 } /by Recast/ { recast = $3 } END { exit !(recast > 1.5 * rays) }' rays.txt ||
  { echo "the rays did not lose the rooms:"; cat rays.txt; exit 1; }
[ -s recast.png ] || { echo "no map drawn"; exit 1; }

"$F" gen-episodes --scene inward.obj --walkable recast --per-category 2 --out eps > /dev/null 2> gen.err ||
  { cat gen.err; exit 1; }
! grep -q "warning" gen.err || { echo "gen-episodes warned with recast:"; cat gen.err; exit 1; }
"$F" gen-episodes --scene inward.obj --per-category 2 --out eps-rays > /dev/null 2> gen-rays.err || true
grep -q "point into the solid" gen-rays.err || { echo "gen-episodes (rays) did not warn:"; cat gen-rays.err; exit 1; }
n=$(for f in eps/*.json.gz; do gzip -dc "$f"; done | grep -o '"episode_id"' | wc -l)
[ "$n" -ge 4 ] || { echo "too few episodes: $n"; cat gen.err; exit 1; }
"$F" run "$ROOT/graphs/baselines/oracle.yaml" --set sim.episodes=eps --set sim.walkable=recast --set sim.width=64 \
  --set sim.height=48 --episodes "$n" --out r.jsonl --quiet > /dev/null 2> err || { cat err r.jsonl; exit 1; }
[ "$(grep -c '"success":1' r.jsonl)" -eq "$n" ] || { echo "the oracle missed a goal"; cat r.jsonl; exit 1; }

# compare-walkable on the same episodes: Recast's area is well over the rays' (whose inward walls
# close the rooms), every episode is reachable on Recast's grid, and the CSV has a row each.
"$F" compare-walkable eps --out cmp.csv > cmp.txt 2> cmp.err || { cat cmp.err; exit 1; }
awk '$1 == "all" { exit !($4 > 1.5) }' cmp.txt || { echo "compare-walkable: Recast's area not above the rays'"; cat cmp.txt; exit 1; }
grep -q "unreachable .*, 0 on recast" cmp.txt || { echo "compare-walkable: unreachable on recast"; cat cmp.txt; exit 1; }
[ "$(($(wc -l < cmp.csv) - 1))" -eq "$n" ] || { echo "compare-walkable: CSV rows"; cat cmp.csv; exit 1; }
! "$F" compare-walkable no-such-dir > /dev/null 2> cmp-bad.err
grep -q "no-such-dir" cmp-bad.err || { echo "compare-walkable: the missing set is not named"; cat cmp-bad.err; exit 1; }

# bench draws its maps on the grid the graph's simulator judged on: the oracle's map of
# episode 0 equals topdown's of it with --walkable recast, and not the rays grid's.
cat > b.yaml <<YAML
name: walkable
episodes: {dir: eps, per_category: 1}
seed: 1
threads: 1
pipelines: 1
maps: {episodes: 1, pixels_per_meter: 40}
out: b
graphs:
  - {file: $ROOT/graphs/baselines/oracle.yaml, set: {sim.width: 64, sim.height: 48, sim.walkable: recast}}
YAML
"$F" bench b.yaml --quiet > /dev/null 2> bench.err || { cat bench.err; exit 1; }
first=eps/straight_easy.json.gz  # episode 0 of the set is its first straight easy one
"$F" topdown --episodes "$first" --episode 0 --walkable recast --out td-recast.png > /dev/null
"$F" topdown --episodes "$first" --episode 0 --out td-rays.png > /dev/null
cmp -s td-recast.png b/maps/oracle/episode-0-straight_easy.png || { echo "bench's map is not Recast's grid"; exit 1; }
! cmp -s td-rays.png b/maps/oracle/episode-0-straight_easy.png || { echo "bench's map is the rays grid"; exit 1; }

set +e
"$F" topdown inward.obj --walkable navmesh > /dev/null 2> bad.err; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "navmesh" bad.err || { echo "bad --walkable: rc $rc"; cat bad.err; exit 1; }
echo ok
