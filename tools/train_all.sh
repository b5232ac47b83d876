#!/usr/bin/env bash
# The whole learning chain from nothing, on 2 cores: demonstrations, keypoint
# clusters, the high-level manager's encoder (SMoG-style, and MoCo-style as
# the baseline), its evaluation and alpha, every WayNet variant (heatmap
# head), the behaviour-cloning baseline, FeudalNav's WayNet on DART-style
# demonstrations, and the manifest of models/. Every step keeps what is already done (collect and
# cluster keep finished trajectories; a model that exists is not retrained;
# an interrupted training resumes from its checkpoint), so running it again
# after a stop continues. FORCE=1 retrains the models.
#   TRAJECTORIES (default 360) train trajectories; VAL (default 40) held-out ones;
#   CLUSTERED (default 160) train trajectories clustered for the encoder;
#   SEED (default 1); BUILD_DIR (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
FN="${BUILD_DIR:-build}/tools/feudalnav"
SEED=${SEED:-1}
start=$(date +%s)
step() { echo "== train_all: $* ($(( $(date +%s) - start )) s)"; }
need() { [ "${FORCE:-0}" = 1 ] || [ ! -f "$1" ]; }

step "demonstrations"
"$FN" collect --split train --trajectories "${TRAJECTORIES:-360}" --out data/demos --seed "$SEED"
"$FN" collect --split val --trajectories "${VAL:-40}" --out data/demos-val --seed "$SEED"

step "keypoint clusters (psi)"
mkdir -p docs/learning
"$FN" cluster data/demos --trajectories "${CLUSTERED:-160}" --report docs/learning/clusters-train.md
"$FN" cluster data/demos-val --report docs/learning/clusters-val.md

step "encoders"
need models/hlm-encoder.pt && "$FN" train encoder --method smog --data data/demos --seed "$SEED" --threads 2 --out models/hlm-encoder.pt
need models/hlm-encoder-moco.pt && "$FN" train encoder --method moco --data data/demos --seed "$SEED" --threads 1 --out models/hlm-encoder-moco.pt
"$FN" eval-encoders models/hlm-encoder.pt models/hlm-encoder-moco.pt --val data/demos-val --seed "$SEED" --out docs/learning

step "WayNet, every input variant"
# Two trainings at a time, one libtorch thread each (one a core): a 1-thread training gives the
# same model whatever runs beside it. Each one's output goes to models/waynet-V.pt.stdout.
waynet() {  # VARIANT
  local out="models/waynet-${1//_/-}.pt"
  need "$out" || return 0
  "$FN" train waynet --variant "$1" --data data/demos --val data/demos-val --seed "$SEED" --steps 8000 --threads 1 \
    --encoder models/hlm-encoder.pt --out "$out" > "$out.stdout" 2>&1 || { echo "train_all: $out failed:"; tail -5 "$out.stdout"; return 1; }
}
bc() {  # the behaviour-cloning baseline, one thread, its output in models/bc.pt.stdout
  need models/bc.pt || return 0
  "$FN" train bc --data data/demos --val data/demos-val --seed "$SEED" --steps 3000 --threads 1 --out models/bc.pt \
    > models/bc.pt.stdout 2>&1 || { echo "train_all: models/bc.pt failed:"; tail -5 models/bc.pt.stdout; return 1; }
}
at_once() {  # "COMMAND ARGS" "COMMAND ARGS": both at once; fails when either does
  local a b=0
  $1 & a=$!
  $2 || b=1
  wait "$a" && [ "$b" = 0 ]
}
at_once "waynet rgbd_mpm3" "waynet rgbd3"   # the two stacked variants, the slowest
at_once "waynet rgbd_mpm" "waynet rgbd"
step "WayNet rgb, and behaviour cloning beside it"
at_once "waynet rgb" bc

step "WayNet on DART-style demonstrations (graphs/ablations/dart.yaml)"
"$FN" collect --split train --trajectories "${TRAJECTORIES:-360}" --out data/demos-dart --seed "$SEED" --action-noise 0.3
mkdir -p docs/learning/dart
need models/waynet-rgbd-mpm-dart.pt && "$FN" train waynet --variant rgbd_mpm --data data/demos-dart --val data/demos-val --seed "$SEED" \
  --steps 8000 --threads 2 --encoder models/hlm-encoder.pt --figure-dir docs/learning/dart --out models/waynet-rgbd-mpm-dart.pt

step "manifest"
"$FN" manifest models
step "done"
