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
#   kept plain DAgger's rounds from filling with turn labels); BASELINE=1 first
#   trains, scores and probes round 0, the same recipe on the demonstrations
#   alone (waynet-VARIANT-s1.pt), which the rounds are compared with.
# The probe runs the graph of the table that uses the variant: rgbd_mpm
# graphs/feudalnav.yaml, rgbd_mpm3 graphs/stacked_feudalnav.yaml, any other
# graphs/ablations/waynet_VARIANT.yaml.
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
case "$V" in
  rgbd_mpm) graph=graphs/feudalnav.yaml ;;
  rgbd_mpm3) graph=graphs/stacked_feudalnav.yaml ;;
  *) graph=graphs/ablations/waynet_$V.yaml ;;
esac
[ -f "$graph" ] || { echo "dagger: no graph of the table uses variant $V ($graph is missing)"; exit 1; }
train() {  # MODEL DATA...: the round's recipe (8000 steps, seed 1, from scratch)
  local m=$1; shift
  [ -f "$m" ] || "$FN" train waynet --variant "$V" "$@" --val "$demos_val" --seed 1 --steps "${STEPS:-8000}" \
    --threads 1 --encoder models/hlm-encoder.pt --figure-dir "$results_dir/figures-$(basename "$m" .pt)" --out "$m"
}
probe() {  # NAME MODEL: the probe's episodes with this WayNet in its graph, beside the twin
  local cfg=$results_dir/probe-$1.yaml
  sed "s|^name: .*|name: probe-$1|; s|^out: .*|out: $results_dir/probe-$1|" configs/probe.yaml > "$cfg"
  sed -i "/^graphs:/a\\  - {file: $graph, name: $1, set: {mlm.model: $2}}" "$cfg"
  "$FN" bench "$cfg" ${PROBE_PER_CATEGORY:+--per-category "$PROBE_PER_CATEGORY"} --compare "$1,feudal_depth_twin" --quiet ||
    echo "dagger: the probe of $2 failed (its table is not made; run it again to resume)"
}
datas=(--data "$demos")
if [ "${BASELINE:-0}" = 1 ]; then
  m=$models_dir/waynet-$VN-s1.pt
  step "round 0: train on the demonstrations alone"
  train "$m" "${datas[@]}"
  "$FN" eval-waynet "$m" --val "$demos_val" --out "$results_dir/eval-$VN-s1.json"
  step "round 0: probe"
  probe "$VN-s1" "$m"
fi
prev=${START:-models/waynet-$VN.pt}
for ((i = 1; i <= rounds; i++)); do
  b=${betas[$((i - 1))]:-${betas[-1]}}
  step "round $i: collect with $prev, beta $b"
  "$FN" collect --split train --trajectories "${TRAJECTORIES:-100}" --dagger "$prev" --beta "$b" --seed $((100 + i)) \
    --takeover "${TAKEOVER:-0}" --out "$data_dir/dagger-$VN/round-$i"
  datas+=(--data "$data_dir/dagger-$VN/round-$i")
  m=$models_dir/waynet-$VN-r$i.pt
  step "round $i: train on ${datas[*]}"
  train "$m" "${datas[@]}"
  step "round $i: held-out clicks"
  "$FN" eval-waynet "$m" --val "$demos_val" --out "$results_dir/eval-$VN-r$i.json"
  step "round $i: probe"
  probe "$VN-r$i" "$m"
  prev=$m
done
step done
