# Goal-override ablation: the learning-free twin (graphs/baselines/feudal_depth_twin.yaml)
# whose DepthWaypoint also heads for a glimpsed goal (confidence >= 0.3, below beta):
# the twin of graphs/ablations/glimpse.yaml.
extends: ../baselines/feudal_depth_twin.yaml
name: twin_glimpse
set:
  mlm.steer_confidence: 0.3
