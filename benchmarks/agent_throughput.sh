#!/usr/bin/env bash
# Throughput of the FeudalNav graph at 640 x 480 with default-size networks
# (untrained: a forward pass costs the same whatever the weights):
#  - steps/s with 1 and 2 threads, and each actor's CPU ms per step with the
#    framework's share (episode thread CPU minus the actors');
#  - batched against unbatched inference at K = 1, 2, 4, 8 pipelines on 2 threads;
#  - the HLM-rate ablation (memory proxy map every k = 1, 2, 4 ticks) on 2 threads.
# Usage: benchmarks/agent_throughput.sh [EPISODES (default 8)] [ACTIONS per episode (default 100)]
# WEIGHTS=bundled runs the networks that ship (models/), and only the 1- and 2-thread rows.
# Figures go to docs/BENCHMARKS.md. Needs python3 to sum the results files.
set -euo pipefail
cd "$(dirname "$0")/.."
F=${BUILD_DIR:-build}/tools/feudalnav
N=${1:-8}; A=${2:-100}
WEIGHTS=${WEIGHTS:-untrained}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
EP=data/episodes/test-14
[ -f "$EP/curved_hard.json.gz" ] || "$F" gen-episodes --split test --per-category 14 --out "$EP" > /dev/null
"$F" init-model --kind encoder --variant rgb --out "$T/enc.pt" > /dev/null
"$F" init-model --kind waynet --variant rgbd_mpm --out "$T/waynet.pt" > /dev/null
MODELS=(--set hlm.encoder="$T/enc.pt" --set mlm.model="$T/waynet.pt")
[ "$WEIGHTS" = bundled ] && MODELS=()
run() {  # label threads pipelines batched [graph]
  local out="$T/$1.jsonl" t0 t1
  t0=$(date +%s.%N)
  "$F" run "${5:-graphs/feudalnav.yaml}" --episodes "$N" --threads "$2" --pipelines "$3" --profile --quiet --out "$out" \
    --set sim.episodes=$EP --set sim.max_actions="$A" "${MODELS[@]}" \
    --set hlm.batched="$4" --set mlm.batched="$4" > /dev/null 2>&1
  t1=$(date +%s.%N)
  python3 - "$out" "$t0" "$t1" "$1" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
wall = float(sys.argv[3]) - float(sys.argv[2])
ticks = sum(r["ticks"] for r in rows)
cpu = {}
for r in rows:
    for k, v in r["numbers"].items():
        if k.startswith("cpu_seconds."): cpu[k[12:]] = cpu.get(k[12:], 0) + v
actors = sum(v for k, v in cpu.items() if k != "episode")
line = f"| {sys.argv[4]} | {ticks} | {wall:.1f} | {ticks / wall:.1f} |"
for k in ["sim", "matcher", "hlm", "mlm", "worker", "judge"]: line += f" {1000 * cpu.get(k, 0) / ticks:.2f} |"
line += f" {1000 * (cpu['episode'] - actors) / ticks:.2f} ({100 * (cpu['episode'] - actors) / cpu['episode']:.1f} %) |"
# A step's CPU against the renderer's alone: the limit for any agent that sees 640 x 480 RGB-D.
line += f" {1000 * cpu['episode'] / ticks:.2f} | {cpu['episode'] / cpu['sim']:.2f} |"
print(line, flush=True)
PY
}
echo "| run | steps | wall s | steps/s | sim ms | matcher ms | hlm ms | mlm ms | worker ms | judge ms | framework ms (share) | step ms | step / sim |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
run "1 thread, K=1" 1 1 true
run "2 threads, K=2" 2 2 true
[ "$WEIGHTS" = bundled ] && exit 0
for k in 1 2 4 8; do
  run "2 threads, K=$k, unbatched" 2 "$k" false
  run "2 threads, K=$k, batched" 2 "$k" true
done
for g in graphs/ablations/hlm_every_1.yaml graphs/feudalnav.yaml graphs/ablations/hlm_every_4.yaml; do
  run "2 threads, K=2, $(basename "$g" .yaml)" 2 2 false "$g"
done
