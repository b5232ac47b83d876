# Worker ablation: look_around_first.yaml's circle at the start, and the same
# circle again after every 40 forward moves (about 10 m of walking;
# look_around_every). Failures often pass near the goal facing away from it;
# circles spread along the path look in every heading from more places, where
# circles on dithering (look_around.yaml) were spent where the agent was stuck.
# Seeing the goal ends a circle, and none starts while it is in view.
extends: ../feudalnav.yaml
name: look_around_every
set:
  worker.look_around_first: true
  worker.look_around_every: 40
  worker.look_around_circle: 24
