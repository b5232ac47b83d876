# The learned table's two main graphs again, with the best of the newer
# WayNets on the 60-episode val probe (docs/LEARNING.md sections 6 and 7):
# Stacked FeudalNav with the seed-1 retraining (probe 40.0 %, bundled model's
# recipe on today's demonstrations) and FeudalNav with the first takeover
# DAgger round (probe 35.0 %). The same 600 episodes and seed as
# configs/learned.yaml, so `feudalnav results results/learned-100
# results/new-weights-100 --compare ...` pairs every episode with the
# bundled weights' and the twin's. Long (1200 episodes): run it in shards,
# CONFIG=configs/new_weights.yaml tools/learned_shards.sh, which resumes.
name: new-weights
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/new-weights-{n}
graphs:
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_seed1, set: {mlm.model: models/seeds/waynet-rgbd-mpm3-seed1.pt}}
  - {file: graphs/feudalnav.yaml, name: feudalnav_t1, set: {mlm.model: models/dagger/waynet-rgbd-mpm-t1.pt}}
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
