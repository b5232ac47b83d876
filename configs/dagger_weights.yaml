# The 600-episode table for the WayNet on three RGB-D frames (the ablation
# without the map, graphs/ablations/waynet_rgbd3.yaml) with its first
# takeover DAgger round, the round that beat its own baseline on the
# 60-episode val probe (40.0 against 26.7 %; docs/LEARNING.md, section 6).
# The same 600 episodes and seed as configs/learned.yaml, so `feudalnav
# results results/learned-100 results/dagger-weights-100 --compare
# waynet_rgbd3_t1,waynet_rgbd3` pairs every episode with the bundled weights'.
# Run it in shards, CONFIG=configs/dagger_weights.yaml tools/learned_shards.sh,
# which resumes.
name: dagger-weights
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/dagger-weights-{n}
graphs:
  - {file: graphs/ablations/waynet_rgbd3.yaml, name: waynet_rgbd3_t1, set: {mlm.model: models/dagger/waynet-rgbd3-t1.pt}}
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
