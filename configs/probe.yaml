# The probe for training decisions (DAgger rounds, capacity): 10 NRNS
# episodes per category on the 20 val houses (never the test set), 60 a
# graph, with the bundled FeudalNav, Stacked FeudalNav and the twin beside
# the candidates (tools/dagger.sh adds each round's WayNet as a graph).
name: probe
episodes:
  dir: data/episodes/val-{n}
  make: feudalnav gen-episodes --split val --per-category {n} --out {dir}
  per_category: 10
seed: 1
threads: 0
pipelines: 0
out: results/probe-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked_feudalnav}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: feudal_depth_twin}
compare:
  - [feudalnav, feudal_depth_twin]
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
