# Goals the keypoint matcher can hardly see: the 14 test houses in the plain
# appearance (split test-plain: the same geometry, hence the same NRNS
# episodes as the test split, with every surface a flat colour), never
# trained on. FeudalNav, Stacked FeudalNav and the learning-free twin, each
# without and with the whole-view goal cue (GoalMatcher view_cue), FeudalNav
# and Stacked FeudalNav also with fainter corners for sparse goals
# (sparse_fast_threshold) and that cue (docs/AGENT.md), and the oracle; 12
# episodes per category (72 a graph). Read against the procedural table
# (docs/RESULTS.md).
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
  - {file: graphs/feudalnav.yaml, name: feudalnav_view, set: {matcher.view_cue: true}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_feudalnav_view, set: {matcher.view_cue: true}}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin_view, set: {matcher.view_cue: true}}
  - {file: graphs/feudalnav.yaml, name: feudalnav_sparse, set: {matcher.sparse_fast_threshold: 4, matcher.view_cue: true}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_feudalnav_sparse, set: {matcher.sparse_fast_threshold: 4, matcher.view_cue: true}}
compare:
  - [feudalnav, feudal_depth_twin]
  - [stacked_feudalnav, feudal_depth_twin]
  - [feudalnav_view, feudalnav]
  - [stacked_feudalnav_view, stacked_feudalnav]
  - [feudalnav_view, feudal_depth_twin_view]
  - [stacked_feudalnav_view, feudal_depth_twin_view]
  - [feudalnav_sparse, feudalnav]
  - [stacked_feudalnav_sparse, stacked_feudalnav]
maps: {episodes: 2, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
