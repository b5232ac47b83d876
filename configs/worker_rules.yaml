# The worker's anti-dithering rules (docs/AGENT.md, "The worker") on the
# episodes of configs/learned.yaml: same episodes, same seed, so each episode
# pairs with FeudalNav's in results/learned-100 (`feudalnav results` reads both together).
# Run it in the learned table's shards, e.g.
# `feudalnav bench configs/worker_rules.yaml --shard 0/10`.
name: worker_rules
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/worker-rules-{n}
graphs:
  - {file: graphs/ablations/keep_turn.yaml, name: keep_turn}
  - {file: graphs/ablations/keep_turn_circle.yaml, name: keep_turn_circle}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
