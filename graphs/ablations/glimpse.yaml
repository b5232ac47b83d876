# Goal-override ablation: FeudalNav whose WayNet also heads for a glimpsed goal,
# a match with confidence >= 0.3 (11 verified inliers) though below beta (0.71).
# On straight episodes the matcher often glimpses a near goal from the start
# (confidence ~0.3) while WayNet turns away; the learning-free twin walks toward
# it and sees it above beta within a few steps (docs/RESULTS.md). 0.3 is a probe,
# not calibrated: graphs/ablations/twin_glimpse.yaml is the twin with the same rule.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
name: glimpse
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  hlm:     {type: MemoryProxyMap, clock: {every: 2}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd-mpm.pt, variant: rgbd_mpm, steer_confidence: 0.3}}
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
