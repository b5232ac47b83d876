#!/usr/bin/env bash
# Seed corpora for the fuzz targets, from the project's own files:
#   graph     every graph in graphs/
#   episodes  episode files made by gen-episodes (gzip, and their JSON)
#   map       the map_server test maps (YAML, "#IMAGE", the PGM)
#   mesh      the test meshes, a generated house's GLB, small OBJ/MTL files
#   sample    one CDR sample per message type and size, from recorded runs
#   replay    those recordings
#   weights   small model files made by init-model, and one cut short
#   trajectory  worker_graph.json files of a small collect, and one cut short
#   names     deploy-group names: good ones, and the hostile ones of tests/cli/security.sh
#   bench_config  every bench config in configs/
# Usage: tests/fuzz/make_corpus.sh FEUDALNAV FUZZ_BUILD_DIR OUT_DIR  (from the repository root)
set -euo pipefail
FN=$1; FB=$2; OUT=$3
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
rm -rf "$OUT"; mkdir -p "$OUT"/{graph,episodes,map,mesh,sample,replay,weights,trajectory,names,bench_config}

cp graphs/*.yaml graphs/*/*.yaml "$OUT/graph/"
cp configs/*.yaml "$OUT/bench_config/"

"$FN" init-model --variant rgb --width 1 --input-width 16 --input-height 16 --out "$OUT/weights/rgb.pt" > /dev/null
"$FN" init-model --kind encoder --variant rgb --width 1 --input-width 16 --input-height 16 --outputs 4 --out "$OUT/weights/enc.pt" > /dev/null
head -c 2000 "$OUT/weights/rgb.pt" > "$OUT/weights/short.pt"

"$FN" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null
for f in "$T"/eps/*.json.gz; do
  b=$(basename "$f" .json.gz); cp "$f" "$OUT/episodes/$b.json.gz"; gzip -dc "$f" > "$OUT/episodes/$b.json"
done

for y in tests/sim/data/*.yaml; do
  img=$(sed -n 's/^image: *//p' "$y")
  { sed 's/^image: .*/image: map.pgm/' "$y"; printf '#IMAGE\n'
    if [ -f "tests/sim/data/$img" ]; then cat "tests/sim/data/$img"; fi; } > "$OUT/map/$(basename "$y" .yaml)"
done

# The mesh target's first byte picks the extension: 0 .glb, 1 .gltf, 2 .obj.
for f in tests/sim/data/*.glb; do { printf '\x00'; cat "$f"; } > "$OUT/mesh/$(basename "$f")"; done
for f in tests/sim/data/*.gltf; do { printf '\x01'; cat "$f"; } > "$OUT/mesh/$(basename "$f")"; done
"$FN" gen-scenes --split test --first 0 --count 1 --out "$T/scene" > /dev/null
{ printf '\x00'; cat "$T"/scene/*.glb; } > "$OUT/mesh/house.glb"
printf '\x02v 0 0 0\nv 1 0 0\nv 0 0 1\nv 1 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 1 0\nf 1/1/1 2/2/1 3/3/1\nf 2/2/1 4/2/1 3/3/1\n' > "$OUT/mesh/quad.obj"
printf '\x02mtllib quad.mtl\no floor\nv 0 0 0\nv 2 0 0\nv 0 0 2\nusemtl wood\nf 1 2 3\no wall\nv 0 0 0\nv 0 2.5 0\nv 2 0 0\ng part\nf 4 5 6\n' > "$OUT/mesh/materials.obj"

# Recordings: an example graph (images) and a short FeudalNav episode at a small
# resolution (every navigation message type), on the bundled weights.
"$FN" run graphs/examples/camera_split.yaml --episodes 1 --set camera.width=16 --set camera.height=12 --set camera.end_at=6 --record "$T/camera.mcap" --out "$T/camera.jsonl" --quiet 2> /dev/null
"$FN" run graphs/feudalnav.yaml --episodes 1 --record "$T/agent.mcap" --out "$T/agent.jsonl" --quiet \
  --set sim.episodes="$T/eps" --set sim.width=32 --set sim.height=24 --set sim.max_actions=6 2> /dev/null
for r in camera agent; do
  "$FB/tests/fuzz/fuzz_seed_samples" "$T/$r.mcap" "$OUT/sample" > /dev/null
done
cp "$T/camera.mcap" "$OUT/replay/camera.mcap"
"$FN" run graphs/examples/counter_chain.yaml --episodes 2 --record "$OUT/replay/counter.mcap" --out "$T/c.jsonl" --quiet 2> /dev/null
cp "$T/agent.mcap" "$OUT/replay/agent.mcap"
"$FN" collect --split train --trajectories 2 --max-actions 8 --width 32 --height 24 --seed 1 --out "$T/demos" > /dev/null 2>&1
i=0; for f in "$T"/demos/Virtual/*/traj_*/worker_graph.json; do cp "$f" "$OUT/trajectory/$((i += 1)).json"; done
head -c 300 "$OUT/trajectory/1.json" > "$OUT/trajectory/short.json"
k=0; for n in camera consumer_2 a-b "-x" "../escaped" "/tmp/abs" "x'; touch INJECTED; echo '" "" "." ".."; do
  printf '%s' "$n" > "$OUT/names/$((k += 1))"; done
printf 'cam\0era' > "$OUT/names/nul"; printf 'cam\nera' > "$OUT/names/newline"
for d in "$OUT"/*/; do echo "corpus: $(ls "$d" | wc -l) seeds in $d ($(du -sh "$d" | cut -f1))"; done
