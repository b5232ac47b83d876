# Goal-override ablation: FeudalNav whose WayNet also heads for a glimpsed goal,
# a match with confidence >= 0.3 (11 verified inliers) though below beta (0.71).
# On straight episodes the matcher often glimpses a near goal from the start
# (confidence ~0.3) while WayNet turns away; the learning-free twin walks toward
# it and sees it above beta within a few steps (docs/RESULTS.md). 0.3 is a probe,
# not calibrated: graphs/ablations/twin_glimpse.yaml is the twin with the same rule.
extends: ../feudalnav.yaml
name: glimpse
set:
  mlm.steer_confidence: 0.3
