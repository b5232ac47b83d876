# FeudalNav (graphs/feudalnav.yaml, unchanged) plus TickLog, a privileged sink that writes a CSV
# row a tick of the goal matcher's output and the ground truth, one file per episode in
# tick_log.dir (tick_log.py beside this file, which is where the module is found: no PYTHONPATH
# needed). It asks why FeudalNav passes within 1 m of the goal without stopping; nothing reads
# the sink, so the agent's episodes are the same as graphs/feudalnav.yaml's. Used by
# configs/near_miss.yaml; the analysis is tools/analysis/near_misses.py.
#   ./build/tools/feudalnav run graphs/analysis/feudalnav_tick_log.yaml --episodes 2 --set tick_log.dir=/tmp/ticks
extends: ../feudalnav.yaml
name: feudalnav_tick_log
actors:
  # the default dir is the one configs/near_miss.yaml names (its out, results/near-miss-100, + /ticks)
  tick_log: {type: "python:tick_log.TickLog", params: {dir: results/near-miss-100/ticks}}
connect:
  - sim.ground_truth -> tick_log.ground_truth
  - matcher.match -> tick_log.match
