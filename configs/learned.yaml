# The learned agent's tables for docs/RESULTS.md: FeudalNav, Stacked
# FeudalNav, every Table 2 ablation of WayNet's input, the HLM-rate
# ablation, the paper's stop rule, the learning-free twin, behaviour cloning
# and the other baselines, on 100 NRNS test
# episodes per category (600 in all) on the 14 generated test houses. Long:
# 7200 episodes, 11.4 hours of 2 cores. tools/learned_shards.sh runs it in 10
# shards (45-120 minutes each), kept in git so that it resumes in a new checkout;
# the finished table is in docs/RESULTS.md and results/learned-100/. --shard
# splits it over machines (docs/BENCH.md). Comments aside, an edit to this file
# or the graphs it names makes a new table: their contents are part of each
# shard's identity (bench.json), so the committed shards would not merge with it.
name: learned
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 100
seed: 1
threads: 0
pipelines: 0
out: results/learned-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/ablations/paper_stop_rule.yaml, name: paper_stop_rule}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
  - {file: graphs/baselines/random.yaml, name: random}
  - {file: graphs/baselines/oracle.yaml, name: oracle}
  - {file: graphs/baselines/bc.yaml, name: bc}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_feudalnav}
  - {file: graphs/ablations/hlm_every_1.yaml, name: hlm_every_1}
  - {file: graphs/ablations/hlm_every_4.yaml, name: hlm_every_4}
  - {file: graphs/ablations/waynet_rgbd.yaml, name: waynet_rgbd}
  - {file: graphs/ablations/waynet_rgbd3.yaml, name: waynet_rgbd3}
  - {file: graphs/ablations/waynet_rgb.yaml, name: waynet_rgb}
# The table's claims, each tested on the same episodes (exact McNemar, Holm
# over all of them, and a bootstrap over houses): the learned agents against
# their learning-free twin, and with the map against without.
compare:
  - [feudalnav, feudal_depth_twin]
  - [stacked_feudalnav, feudal_depth_twin]
  - [feudalnav, waynet_rgbd]
  - [stacked_feudalnav, waynet_rgbd3]
maps: {episodes: 4, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
