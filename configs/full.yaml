# The NRNS-size test set: 1000 episodes per category (6000 in all) on the 14
# generated test houses, as many as NRNS's own test set has; every house gives
# its share (71-72 per category; `gen-episodes --per-category 1000` makes it in
# about 2.5 minutes). FeudalNav, its learning-free twin and the oracle.
# Long: about 20 hours of 2 cores at the 600-episode table's rate (docs/RESULTS.md).
# `CONFIG=configs/full.yaml tools/learned_shards.sh 0 100` runs it in 100 shards
# (60 episodes a graph each, 10-25 minutes), whose results are kept in git as
# they finish (.gitignore) so that a later checkout resumes them; on a cluster,
# tools/slurm/submit.sh (docs/BENCH.md). The table goes to docs/RESULTS.md beside
# the 100-per-category one.
name: full
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 1000
seed: 1
threads: 0
pipelines: 0
out: results/full-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
  - {file: graphs/baselines/oracle.yaml, name: oracle}
compare:
  - [feudalnav, feudal_depth_twin]
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
