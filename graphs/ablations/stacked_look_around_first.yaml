# Worker ablation: Stacked FeudalNav with the full circle at the start of each
# episode (look_around_first: 24 turns of 15 degrees before any waypoint), as
# look_around_first.yaml does for FeudalNav. Seeing the goal ends the circle;
# nothing else is changed.
extends: ../stacked_feudalnav.yaml
name: stacked_look_around_first
set:
  worker.look_around_first: true
  worker.look_around_circle: 24
