# The glimpse rule (graphs/ablations/glimpse.yaml, twin_glimpse.yaml: head for
# goal matches below beta but with confidence >= 0.3) on the episodes of
# configs/learned.yaml: same episodes, same seed, so each episode pairs with the
# learned table's (`feudalnav results` reads both directories together). Run it in the learned table's
# shards, e.g. `feudalnav bench configs/glimpse.yaml --shard 0/10`.
name: glimpse
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/glimpse-{n}
graphs:
  - {file: graphs/ablations/glimpse.yaml, name: glimpse}
  - {file: graphs/ablations/twin_glimpse.yaml, name: twin_glimpse}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
