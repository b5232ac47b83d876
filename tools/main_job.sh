#!/usr/bin/env bash
# The main job: image-goal episodes by the NRNS protocol on the 14 generated
# test houses, run through the baseline graphs in parallel pipelines and scored
# by the judge (success, SPL per category). Until the FeudalNav agent exists,
# the baselines are the oracle (upper bound, privileged) and a learning-free
# depth explorer (an agent).
#   PER_CATEGORY=N (default 14: one per category on each test house) episodes per category; BUILD_DIR (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BUILD_DIR:-build}/tools/feudalnav
N=${PER_CATEGORY:-14}
EP=data/episodes/test-$N
if [ ! -f "$EP/curved_hard.json.gz" ]; then
  "$B" gen-episodes --split test --per-category "$N" --out "$EP"
fi
mkdir -p results
for g in oracle depth_explorer; do
  echo "== $g on $((6 * N)) episodes of $EP"
  "$B" run "graphs/baselines/$g.yaml" --episodes $((6 * N)) --out "results/$g.jsonl" --quiet \
    --set "sim.episodes=$EP"
done
