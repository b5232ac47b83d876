# The probe for the second goal cue (docs/AGENT.md, "The second goal cue"):
# NRNS episodes on the 20 val houses in the plain appearance (split
# val-plain: the val houses' geometry, so the val probe's episodes, with every
# surface a flat colour), never the test set. FeudalNav without the view cue,
# and with it at the calibrated threshold and at others, held for 1-3 ticks
# or taken one tick after its peak; with sparse goals detected at FAST 4,
# alone and with the view cue.
name: probe_plain
episodes:
  dir: data/episodes/val-plain-{n}
  make: feudalnav gen-episodes --split val-plain --per-category {n} --out {dir}
  per_category: 5
seed: 1
threads: 0
pipelines: 0
out: results/probe-plain-{n}
graphs:
  - {file: graphs/feudalnav.yaml, name: feudalnav}
  - {file: graphs/feudalnav.yaml, name: v70_2, set: {matcher.view_cue: true, matcher.view_threshold: 0.7, matcher.view_ticks: 2}}
  - {file: graphs/feudalnav.yaml, name: v75_1, set: {matcher.view_cue: true, matcher.view_threshold: 0.75, matcher.view_ticks: 1}}
  - {file: graphs/feudalnav.yaml, name: v70_3, set: {matcher.view_cue: true, matcher.view_threshold: 0.7, matcher.view_ticks: 3}}
  - {file: graphs/feudalnav.yaml, name: v65_2, set: {matcher.view_cue: true, matcher.view_threshold: 0.65, matcher.view_ticks: 2}}
  - {file: graphs/feudalnav.yaml, name: v60_2, set: {matcher.view_cue: true, matcher.view_threshold: 0.6, matcher.view_ticks: 2}}
  - {file: graphs/feudalnav.yaml, name: peak75_1, set: {matcher.view_cue: true, matcher.view_threshold: 0.75, matcher.view_ticks: 1, matcher.view_peak: true}}
  - {file: graphs/feudalnav.yaml, name: peak70_1, set: {matcher.view_cue: true, matcher.view_threshold: 0.7, matcher.view_ticks: 1, matcher.view_peak: true}}
  - {file: graphs/feudalnav.yaml, name: sparse4, set: {matcher.sparse_fast_threshold: 4}}
  - {file: graphs/feudalnav.yaml, name: sparse4_v70_2, set: {matcher.sparse_fast_threshold: 4, matcher.view_cue: true, matcher.view_threshold: 0.7, matcher.view_ticks: 2}}
compare:
  - [v70_2, feudalnav]
  - [sparse4, feudalnav]
  - [sparse4_v70_2, feudalnav]
maps: {episodes: 0, videos: 0}
intervals: {bootstrap: 2000, seed: 1}
