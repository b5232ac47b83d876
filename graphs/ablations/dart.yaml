# Training ablation: FeudalNav with a WayNet trained on DART-style demonstrations
# (`feudalnav collect --action-noise 0.3`: 30 % of the clicks execute another
# cell's actions while the frame keeps the demonstrator's click), so that it has
# seen how to recover from states off the demonstrator's path: turned the wrong
# way, facing a wall. The clean-data WayNet dithers on the spot in such states
# (docs/RESULTS.md). Everything else is graphs/feudalnav.yaml.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
name: dart
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  hlm:     {type: MemoryProxyMap, clock: {every: 2}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd-mpm-dart.pt, variant: rgbd_mpm}}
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
