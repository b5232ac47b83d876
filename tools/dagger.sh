#!/usr/bin/env bash
# DAgger rounds for one WayNet variant (docs/LEARNING.md, "DAgger"): round i
# rolls the previous round's WayNet out on the train houses with beta_i
# (collect --dagger; the demonstrator labels every frame), trains a WayNet
# from scratch on the demonstrations and every round so far (8000 steps, seed
# 1, as the baseline), scores it on the held-out clicks (eval-waynet) and on
# the probe episodes of the val houses (bench, configs/probe.yaml). Every step
# keeps what is done, so running it again after a stop continues.
#   VARIANT (default rgbd_mpm); ROUNDS (3); BETAS ("0.5 0.25 0.125");
#   TRAJECTORIES per round (100); STEPS per training (8000); BUILD_DIR (build);
#   START (the first learner, default models/waynet-VARIANT.pt); DEMOS and
#   DEMOS_VAL (data/demos, data/demos-val: tools/train_all.sh makes them);
#   OUT (where rounds, models and probes go; default: data/, models/dagger/
#   and results/dagger/); PROBE_PER_CATEGORY (the probe's, 10); TAKEOVER (collect
#   --takeover: the demonstrator drives after N frames in place, 0 = never; 4
#   kept plain DAgger's rounds from filling with turn labels).
set -euo pipefail
cd "$(dirname "$0")/.."
FN="${BUILD_DIR:-build}/tools/feudalnav"
V=${VARIANT:-rgbd_mpm}; VN=${V//_/-}
read -r -a betas <<< "${BETAS:-0.5 0.25 0.125}"
rounds=${ROUNDS:-3}
start=$(date +%s)
step() { echo "== dagger $V: $* ($(( $(date +%s) - start )) s)"; }
demos=${DEMOS:-data/demos}; demos_val=${DEMOS_VAL:-data/demos-val}
for d in "$demos" "$demos_val"; do [ -d "$d" ] || { echo "dagger: $d is missing (run tools/train_all.sh)"; exit 1; }; done
data_dir=${OUT:+$OUT/data}; data_dir=${data_dir:-data}
models_dir=${OUT:+$OUT/models}; models_dir=${models_dir:-models/dagger}
results_dir=${OUT:+$OUT/results}; results_dir=${results_dir:-results/dagger}
mkdir -p "$models_dir" "$results_dir"
prev=${START:-models/waynet-$VN.pt}
datas=(--data "$demos")
for ((i = 1; i <= rounds; i++)); do
  b=${betas[$((i - 1))]:-${betas[-1]}}
  step "round $i: collect with $prev, beta $b"
  "$FN" collect --split train --trajectories "${TRAJECTORIES:-100}" --dagger "$prev" --beta "$b" --seed $((100 + i)) \
    --takeover "${TAKEOVER:-0}" --out "$data_dir/dagger-$VN/round-$i"
  datas+=(--data "$data_dir/dagger-$VN/round-$i")
  m=$models_dir/waynet-$VN-r$i.pt
  step "round $i: train on ${datas[*]}"
  [ -f "$m" ] || "$FN" train waynet --variant "$V" "${datas[@]}" --val "$demos_val" --seed 1 --steps "${STEPS:-8000}" \
    --threads 1 --encoder models/hlm-encoder.pt --figure-dir "$results_dir/figures-$VN-r$i" --out "$m"
  step "round $i: held-out clicks"
  "$FN" eval-waynet "$m" --val "$demos_val" --out "$results_dir/eval-$VN-r$i.json"
  step "round $i: probe"
  graph=graphs/feudalnav.yaml; [ "$V" = rgbd_mpm3 ] && graph=graphs/stacked_feudalnav.yaml
  cfg=$results_dir/probe-$VN-r$i.yaml  # the probe with this round's WayNet as one more graph
  sed "s|^name: .*|name: probe-$VN-r$i|; s|^out: .*|out: $results_dir/probe-$VN-r$i|" configs/probe.yaml > "$cfg"
  sed -i "/^graphs:/a\\  - {file: $graph, name: r$i, set: {mlm.model: $m}}" "$cfg"
  "$FN" bench "$cfg" ${PROBE_PER_CATEGORY:+--per-category "$PROBE_PER_CATEGORY"} --compare "r$i,feudal_depth_twin" --quiet || true
  prev=$m
done
step done
