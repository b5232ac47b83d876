# Ablation: FeudalNav (graphs/feudalnav.yaml) with the paper's goal override and stop rule.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
# The paper's goal handling: once the matcher sees the goal, the matched keypoints'
# mean is the waypoint, and the worker stops when the depth there is <= 1 m.
# graphs/feudalnav.yaml locates the goal camera instead (docs/AGENT.md).
# alpha 0.25 is calibrated for models/hlm-encoder.pt by `feudalnav eval-encoders` (docs/LEARNING.md);
# the map is drawn at WayNet's input size (96 x 72), as in training.
name: paper_stop_rule
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71}}
  hlm:     {type: MemoryProxyMap, clock: {every: 2}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd-mpm.pt, variant: rgbd_mpm}}
  worker:  {type: Worker, params: {epsilon: 0.1}}
  judge:   {type: ImageGoalJudge}
connect:
  - sim.rgb -> [matcher.rgb, hlm.rgb, mlm.rgb, worker.rgb]
  - sim.depth -> [matcher.depth, mlm.depth]
  - sim.goal -> matcher.goal
  - hlm.map -> mlm.map
  - matcher.match -> [mlm.goal, worker.goal]
  - mlm.waypoint -> worker.waypoint
  - {from: worker.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
