# Ablation: FeudalNav (graphs/feudalnav.yaml) with the paper's goal override and stop rule.
# The paper's goal handling: once the matcher sees the goal, the matched keypoints'
# mean is the waypoint, and the worker stops when the depth there is <= 1 m.
# graphs/feudalnav.yaml locates the goal camera instead (docs/AGENT.md).
extends: ../feudalnav.yaml
name: paper_stop_rule
unset: [matcher.locate, worker.stop_rule]
