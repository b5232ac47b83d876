name: probe-demos2
episodes:
  dir: data/episodes/val-{n}
  make: feudalnav gen-episodes --split val --per-category {n} --out {dir}
  per_category: 10
seed: 1
threads: 1
pipelines: 0
out: exp/probe-demos2-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: demos2, set: {mlm.model: exp/waynet-rgbd-mpm-demos2.pt}}
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
