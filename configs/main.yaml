# The main job (tools/main_job.sh): the baselines and FeudalNav's learning-free
# twin on the bundled NRNS test
# episodes, 14 per category (one per category on each of the 14 test houses),
# made on first use. `--per-category 1000` runs the full 6000-episode set.
name: main
episodes:
  dir: data/episodes/test-{n}
  make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
  per_category: 14
seed: 1
threads: 0      # the machine's cores
pipelines: 0    # one per thread
out: results/main-{n}
graphs:
  - {file: graphs/baselines/oracle.yaml, name: oracle}
  - {file: graphs/baselines/depth_explorer.yaml, name: depth_explorer}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
  - {file: graphs/baselines/random.yaml, name: random}
maps: {episodes: 6, videos: 1}
intervals: {bootstrap: 2000, seed: 1}
