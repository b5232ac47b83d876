# Worker ablation: FeudalNav whose worker turns a full circle (24 turns of 15
# degrees) at the start of each episode, before it follows any waypoint
# (look_around_first). Failures mostly end near the goal without seeing it, and
# a short episode starts about 2 m from its goal: one look in every heading from
# the start may find it. Seeing the goal ends the circle; nothing else is changed.
extends: ../feudalnav.yaml
name: look_around_first
set:
  worker.look_around_first: true
  worker.look_around_circle: 24
