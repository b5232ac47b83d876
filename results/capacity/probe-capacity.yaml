name: probe-capacity
episodes:
  dir: data/episodes/val-{n}
  make: feudalnav gen-episodes --split val --per-category {n} --out {dir}
  per_category: 10
seed: 1
threads: 1
pipelines: 0
out: exp/probe-capacity-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: s1, set: {mlm.model: exp/waynet-rgbd-mpm-s1.pt}}
  - {file: graphs/feudalnav.yaml, name: steps24k, set: {mlm.model: exp/waynet-rgbd-mpm-24k.pt}}
  - {file: graphs/feudalnav.yaml, name: w32, set: {mlm.model: exp/waynet-rgbd-mpm-w32.pt}}
compare:
  - [steps24k, s1]
  - [w32, s1]
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
