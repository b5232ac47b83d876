#!/usr/bin/env bash
# DAgger rounds for one WayNet variant (docs/LEARNING.md, "DAgger"): round i
# rolls the previous round's WayNet out on the train houses with beta_i
# (collect --dagger; the demonstrator labels every frame), trains a WayNet
# from scratch on the demonstrations and every round so far (8000 steps, seed
# 1, as the baseline), scores it on the held-out clicks (eval-waynet) and on
# the probe episodes of the val houses (bench, configs/probe.yaml). Every step
# keeps what is done, so running it again after a stop continues.
#   VARIANT (default rgbd_mpm); ROUNDS (3); BETAS ("0.5 0.25 0.125");
#   TRAJECTORIES per round (100); BUILD_DIR (build); START (the first learner,
#   default models/waynet-VARIANT.pt). Needs data/demos and data/demos-val
#   (tools/train_all.sh makes them).
set -euo pipefail
cd "$(dirname "$0")/.."
FN="${BUILD_DIR:-build}/tools/feudalnav"
V=${VARIANT:-rgbd_mpm}; VN=${V//_/-}
read -r -a betas <<< "${BETAS:-0.5 0.25 0.125}"
rounds=${ROUNDS:-3}
start=$(date +%s)
step() { echo "== dagger $V: $* ($(( $(date +%s) - start )) s)"; }
for d in data/demos data/demos-val; do [ -d "$d" ] || { echo "dagger: $d is missing (run tools/train_all.sh)"; exit 1; }; done
mkdir -p models/dagger results/dagger
prev=${START:-models/waynet-$VN.pt}
datas=(--data data/demos)
for ((i = 1; i <= rounds; i++)); do
  b=${betas[$((i - 1))]:-${betas[-1]}}
  step "round $i: collect with $prev, beta $b"
  "$FN" collect --split train --trajectories "${TRAJECTORIES:-100}" --dagger "$prev" --beta "$b" --seed $((100 + i)) \
    --out "data/dagger-$VN/round-$i"
  datas+=(--data "data/dagger-$VN/round-$i")
  m=models/dagger/waynet-$VN-r$i.pt
  step "round $i: train on ${datas[*]}"
  [ -f "$m" ] || "$FN" train waynet --variant "$V" "${datas[@]}" --val data/demos-val --seed 1 --steps 8000 --threads 1 \
    --encoder models/hlm-encoder.pt --figure-dir "results/dagger/figures-$VN-r$i" --out "$m"
  step "round $i: held-out clicks"
  "$FN" eval-waynet "$m" --val data/demos-val --out "results/dagger/eval-$VN-r$i.json"
  step "round $i: probe"
  graph=graphs/feudalnav.yaml; [ "$V" = rgbd_mpm3 ] && graph=graphs/stacked_feudalnav.yaml
  cfg=results/dagger/probe-$VN-r$i.yaml  # the probe with this round's WayNet as one more graph
  sed "s|^name: .*|name: probe-$VN-r$i|; s|^out: .*|out: results/dagger/probe-$VN-r$i|" configs/probe.yaml > "$cfg"
  sed -i "/^graphs:/a\\  - {file: $graph, name: r$i, set: {mlm.model: $m}}" "$cfg"
  "$FN" bench "$cfg" --compare "r$i,feudal_depth_twin" --quiet || true
  prev=$m
done
step done
