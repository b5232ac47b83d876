# The learning-free twin of FeudalNav: the same goal matcher and worker, with
# a mid-level manager that points at the deepest free column of the depth
# image (DepthWaypoint) and the same goal override. No model files.
extends: ../feudalnav.yaml
name: feudal_depth_twin
remove: [hlm]
disconnect: [sim.rgb -> mlm.rgb]
actors:
  mlm: {type: DepthWaypoint, clock: {every: 2}}
