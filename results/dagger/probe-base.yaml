name: probe-base
episodes:
  dir: data/episodes/val-{n}
  make: feudalnav gen-episodes --split val --per-category {n} --out {dir}
  per_category: 10
seed: 1
threads: 0
pipelines: 0
out: results/probe-base-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: bundled}
  - {file: graphs/feudalnav.yaml, name: s1, set: {mlm.model: exp/waynet-rgbd-mpm-s1.pt}}
  - {file: graphs/baselines/feudal_depth_twin.yaml, name: twin}
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
