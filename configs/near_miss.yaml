# Why FeudalNav passes within 1 m of the goal and does not stop: FeudalNav with the seed-1 WayNet
# (as feudalnav_seed1 of configs/seeds.yaml: same episodes, seed and weights, so its results equal
# results/seeds-100's episode for episode) with a tick log beside it
# (graphs/analysis/feudalnav_tick_log.yaml: one CSV a tick per episode, in tick_log.dir).
# Shards 0 and 1 of 10 (120 episodes, about 10 min each on one thread) are what the analysis uses:
#   PYTHONPATH=build/python ./build/tools/feudalnav bench configs/near_miss.yaml --shard 0/10 --maps 0
#   PYTHONPATH=build/python ./build/tools/feudalnav bench configs/near_miss.yaml --shard 1/10 --maps 0
#   /usr/bin/python3 tools/analysis/near_misses.py results/near-miss-100/shard-0-of-10 results/near-miss-100/shard-1-of-10
# One thread a shard, so that two shards run side by side on 2 cores. bench.json records the
# `set:` below, which is how near_misses.py finds the tick logs of a bench directory.
name: near_miss
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 1
pipelines: 1
out: results/near-miss-{n}
graphs:
  - file: graphs/analysis/feudalnav_tick_log.yaml
    name: feudalnav_seed1_log
    set: {mlm.model: models/seeds/waynet-rgbd-mpm-seed1.pt, tick_log.dir: results/near-miss-100/ticks}
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
