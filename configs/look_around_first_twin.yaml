# The start circle of configs/look_around_first.yaml for the learning-free twin
# (graphs/ablations/twin_look_around_first.yaml), on the same episodes with the
# same seed, so each episode pairs with the table's in results/learned-100.
# Resumable shards, as the table:
#   CONFIG=configs/look_around_first_twin.yaml tools/learned_shards.sh
#   ./build/tools/feudalnav results results/learned-100/shard-* results/look-around-first-twin-100/shard-* \
#     --compare twin_look_around_first,feudal_depth_twin
name: look_around_first_twin
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 1
pipelines: 1
out: results/look-around-first-twin-{n}
graphs:
  - {file: graphs/ablations/twin_look_around_first.yaml, name: twin_look_around_first}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
