# Goals the keypoint matcher can hardly see: the 14 test houses in the plain
# appearance (split test-plain: the same geometry, hence the same NRNS
# episodes as the test split, with every surface a flat colour), never
# trained on. FeudalNav, Stacked FeudalNav, the learning-free twin and the
# oracle, 12 episodes per category (72 a graph); read against the procedural
# table (docs/RESULTS.md).
name: plain
episodes:
  dir: data/episodes/test-plain-{n}
  make: feudalnav gen-episodes --split test-plain --per-category {n} --out {dir}
  per_category: 12
seed: 1
threads: 0
pipelines: 0
out: results/plain-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_feudalnav}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
  - {file: graphs/baselines/oracle.yaml, name: oracle}
compare:
  - [feudalnav, feudal_depth_twin]
  - [stacked_feudalnav, feudal_depth_twin]
maps: {episodes: 2, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
