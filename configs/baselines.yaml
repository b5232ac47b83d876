# The baselines' and the learning-free twin's tables for docs/RESULTS.md:
# 100 NRNS test episodes per category (600 in all) on the 14 generated test
# houses, made on first use. ~1.5 h on 2 cores, dominated by the twin (its
# matcher and worker run ORB on every 640 x 480 frame).
name: baselines
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/baselines-{n}
graphs:
  - {file: graphs/baselines/oracle.yaml, name: oracle}
  - {file: graphs/baselines/random.yaml, name: random}
  - {file: graphs/baselines/depth_explorer.yaml, name: depth_explorer}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
