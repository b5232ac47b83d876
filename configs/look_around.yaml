# The worker's look-around (graphs/ablations/look_around.yaml) on the episodes of
# configs/learned.yaml: same episodes, same seed, so each episode pairs with
# FeudalNav's in results/learned-100 (`feudalnav results` reads both together).
# Shards 2 and 3 are the probe (shards 0 and 1 are those the near-miss analysis
# that suggested it looked at), one thread each, side by side:
#   ./build/tools/feudalnav bench configs/look_around.yaml --shard 2/10
#   ./build/tools/feudalnav bench configs/look_around.yaml --shard 3/10
#   ./build/tools/feudalnav results results/learned-100/shard-{2,3}-of-10 results/look-around-100/shard-{2,3}-of-10 --compare look_around,feudalnav
name: look_around
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 1
pipelines: 1
out: results/look-around-{n}
graphs:
  - {file: graphs/ablations/look_around.yaml, name: look_around}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
