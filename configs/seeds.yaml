# The training seed's spread on the 600-episode table (docs/RESULTS.md, "Three
# training seeds"): FeudalNav's and Stacked FeudalNav's WayNets trained with
# seeds 1, 2 and 3 by one recipe on the same demonstrations (docs/LEARNING.md
# section 7; Stacked seed 1 is in configs/new_weights.yaml). The same 600
# episodes and seed as configs/learned.yaml, so `feudalnav results
# results/learned-100 results/new-weights-100 results/seeds-100` pairs every
# episode with the bundled weights' and the twin's. Long (3000 episodes): run it
# in shards, CONFIG=configs/seeds.yaml tools/learned_shards.sh, which resumes.
# The models are made by the commands in models/seeds/MANIFEST.md.
name: seeds
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/seeds-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav_seed1, set: {mlm.model: models/seeds/waynet-rgbd-mpm-seed1.pt}}
  - {file: graphs/feudalnav.yaml, name: feudalnav_seed2, set: {mlm.model: models/seeds/waynet-rgbd-mpm-seed2.pt}}
  - {file: graphs/feudalnav.yaml, name: feudalnav_seed3, set: {mlm.model: models/seeds/waynet-rgbd-mpm-seed3.pt}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_seed2, set: {mlm.model: models/seeds/waynet-rgbd-mpm3-seed2.pt}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_seed3, set: {mlm.model: models/seeds/waynet-rgbd-mpm3-seed3.pt}}
# FeudalNav's three seeds, reported over the seeds; Stacked FeudalNav's third seed is in
# results/new-weights-100, so its group is given to `feudalnav results --seed-group` (docs/RESULTS.md).
seed_groups:
  feudalnav_seeds: [feudalnav_seed1, feudalnav_seed2, feudalnav_seed3]
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
