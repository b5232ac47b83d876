# A full circle at the start of each episode (graphs/ablations/look_around_first.yaml)
# on the episodes of configs/learned.yaml: same episodes, same seed, so each episode
# pairs with FeudalNav's in results/learned-100. It was probed on shards 2 and 3, as
# configs/look_around.yaml, then run on all ten, one thread each (results in git):
#   ./build/tools/feudalnav bench configs/look_around_first.yaml --shard K/10     (K = 0 .. 9)
#   ./build/tools/feudalnav results results/learned-100/shard-* results/look-around-first-100/shard-* --compare look_around_first,feudalnav
name: look_around_first
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 1
pipelines: 1
out: results/look-around-first-{n}
graphs:
  - {file: graphs/ablations/look_around_first.yaml, name: look_around_first}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
