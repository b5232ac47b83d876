# The main job (tools/main_job.sh): FeudalNav with the bundled weights
# (models/) beside its learning-free twin and the baselines, on the bundled
# NRNS test episodes: 5 per category spread over the 14 generated test houses
# (30 in all), made on first use; about 5 minutes on 2 cores. configs/learned.yaml
# is the full comparison (every learned variant, 100 per category).
name: main
episodes:  # the 100-per-category set thinned evenly: every test house, a subset of the learned table's episodes
  dir: data/episodes/test-{n}-of-100
  make: feudalnav gen-episodes --split test --per-category {n} --spread-from 100 --out {dir}
  per_category: 5
seed: 1
threads: 0      # the machine's cores
pipelines: 0    # one per thread
out: results/main-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
  - {file: graphs/baselines/random.yaml, name: random}
  - {file: graphs/baselines/oracle.yaml, name: oracle}
compare:  # the learned agent against its learning-free twin, on the same episodes
  - [feudalnav, feudal_depth_twin]
maps: {episodes: 4, videos: 1}
intervals: {bootstrap: 2000, seed: 1}
