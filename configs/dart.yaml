# The DART-trained WayNet (graphs/ablations/dart.yaml) on the episodes of
# configs/learned.yaml: same episodes, same seed, so each episode pairs with the
# learned table's (`feudalnav results` reads both directories together). Run it in the learned table's
# shards, e.g. `feudalnav bench configs/dart.yaml --shard 0/10`.
name: dart
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/dart-{n}
graphs:
  - {file: graphs/ablations/dart.yaml, name: dart}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
