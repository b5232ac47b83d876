# FeudalNav (paper, Fig. 2): high-level manager (memory proxy map, every 2 ticks), WayNet on
# RGB-D + map (every t = 2 ticks: 2 worker actions per waypoint), worker, keypoint goal matcher.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
# The matcher locates the goal camera by PnP once it sees the goal: the waypoint
# heads for that position and the worker stops within 0.5 m of it (docs/AGENT.md,
# "Goal position"); graphs/ablations/paper_stop_rule.yaml keeps the paper's rule.
# alpha 0.25 is calibrated for models/hlm-encoder.pt by `feudalnav eval-encoders` (docs/LEARNING.md);
# the map is drawn at WayNet's input size (96 x 72), as in training.
name: feudalnav
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  hlm:     {type: MemoryProxyMap, clock: {every: 2}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd-mpm.pt, variant: rgbd_mpm}}
  worker:  {type: Worker, params: {epsilon: 0.1, stop_rule: position}}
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
