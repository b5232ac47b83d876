# Where the sparse-goal measures act on the procedural test houses: the
# episodes of the 100-per-category test set whose goal image has at most 300
# ORB keypoints (GoalMatcher sparse_goal_keypoints, view_max_goal_keypoints),
# the only ones in which `sparse_fast_threshold: 4` and `view_cue: true` are
# in use (74 of the 600; bench runs the first 8 of each category, 48). On
# every other episode they are off and the actions are those of the graph
# without them. FeudalNav without and with them, on the same
# episodes (docs/RESULTS.md).
name: few_keypoints
episodes:
  dir: data/episodes/test-100-few-keypoints
  make: >-
    { [ -d data/episodes/test-100 ] || feudalnav gen-episodes --split test --per-category 100 --out data/episodes/test-100; } &&
    feudalnav run graphs/examples/goal_keypoints.yaml --episodes 600 --set sim.episodes=data/episodes/test-100
    --threads 1 --quiet --out {dir}.census.jsonl &&
    tools/episodes_subset.py {dir}.census.jsonl view_cue=1 data/episodes/test-100 {dir}
  per_category: 8  # the fewest of a category (curved_medium); bench runs as many of each
seed: 1
threads: 0
pipelines: 0
out: results/few-keypoints-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/feudalnav.yaml, name: feudalnav_sparse, set: {matcher.sparse_fast_threshold: 4, matcher.view_cue: true}}
compare:
  - [feudalnav_sparse, feudalnav]
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
