# Worker ablation: FeudalNav whose worker keeps a run of turns on the spot going
# the way it started (keep_turn_direction) and moves forward after a full circle
# (24 turns of 15 degrees: max_turns_in_place). The single-frame WayNet can click the
# lower-left and lower-right cells in turn for a whole episode, dithering on the
# spot (docs/RESULTS.md, "How much each agent walks"); nothing else is changed.
extends: ../feudalnav.yaml
name: keep_turn_circle
set:
  worker.keep_turn_direction: true
  worker.max_turns_in_place: 24
