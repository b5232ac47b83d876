# A full circle at the start and after every 40 forward moves
# (graphs/ablations/look_around_every.yaml) on the episodes of configs/learned.yaml:
# same episodes, same seed, so each episode pairs with FeudalNav's in
# results/learned-100 and with the start circle's alone in results/look-around-first-100.
# The probe is shards 2 and 3, one thread each, side by side:
#   ./build/tools/feudalnav bench configs/look_around_every.yaml --shard 2/10
#   ./build/tools/feudalnav bench configs/look_around_every.yaml --shard 3/10
#   ./build/tools/feudalnav results results/learned-100/shard-{2,3}-of-10 results/look-around-first-100/shard-{2,3}-of-10 \
#     results/look-around-every-100/shard-{2,3}-of-10 --compare look_around_every,look_around_first --compare look_around_every,feudalnav
name: look_around_every
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 1
pipelines: 1
out: results/look-around-every-{n}
graphs:
  - {file: graphs/ablations/look_around_every.yaml, name: look_around_every}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
