#!/usr/bin/env bash
# The main job: `feudalnav bench configs/main.yaml` — FeudalNav (bundled weights) and the baselines on
# image-goal episodes made by the NRNS protocol on the 14 generated test houses
# (bench makes data/episodes/test-N first when missing, by the config's
# episodes.make), in parallel pipelines, scored by the judge:
# results/main-N/table.{md,csv,json}, chart.png, maps and a video. Running it
# again resumes (finished episodes are kept).
#   PER_CATEGORY=N (default 5) episodes per category; BUILD_DIR (default build)
#   Further arguments go to `feudalnav bench` (e.g. --threads 1, --shard 0/4).
set -euo pipefail
cd "$(dirname "$0")/.."
exec "${BUILD_DIR:-build}/tools/feudalnav" bench configs/main.yaml --per-category "${PER_CATEGORY:-5}" "$@"
