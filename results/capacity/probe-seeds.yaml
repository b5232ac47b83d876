name: probe-seeds
episodes:
  dir: data/episodes/val-{n}
  make: feudalnav gen-episodes --split val --per-category {n} --out {dir}
  per_category: 10
seed: 1
threads: 1
pipelines: 0
out: exp/probe-seeds-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: seed2, set: {mlm.model: exp/waynet-rgbd-mpm-seed2.pt}}
  - {file: graphs/feudalnav.yaml, name: seed3, set: {mlm.model: exp/waynet-rgbd-mpm-seed3.pt}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked-seed1, set: {mlm.model: exp/waynet-rgbd-mpm3-seed1.pt}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked-seed2, set: {mlm.model: exp/waynet-rgbd-mpm3-seed2.pt}}
  - {file: graphs/stacked_feudalnav.yaml, name: stacked-seed3, set: {mlm.model: exp/waynet-rgbd-mpm3-seed3.pt}}
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
