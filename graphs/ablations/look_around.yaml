# Worker ablation: FeudalNav whose worker turns a full circle when it dithers
# (look_around_window): 9 or more of its last 12 actions were turns on the spot,
# at least 3 each way. Near misses turn on the spot most of the time they are
# within 1 m of the goal yet see few headings, and a full turn at their closest
# pose finds the goal in half of them (docs/RESULTS.md, "Why failures that pass
# the goal do not stop"). Seeing the goal ends the circle; after one, 48 actions
# pass before the next may begin. Nothing else is changed.
extends: ../feudalnav.yaml
name: look_around
set:
  worker.look_around_window: 12
  worker.look_around_turns: 9
  worker.look_around_circle: 24
  worker.look_around_pause: 48
