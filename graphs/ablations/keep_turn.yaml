# Worker ablation: FeudalNav whose worker keeps a run of turns on the spot going
# the way it started (keep_turn_direction). The single-frame WayNet can click the
# lower-left and lower-right cells in turn for a whole episode, dithering on the
# spot (docs/RESULTS.md, "How much each agent walks"); nothing else is changed.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
name: keep_turn
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  hlm:     {type: MemoryProxyMap, clock: {every: 2}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd-mpm.pt, variant: rgbd_mpm}}
  worker:  {type: Worker, params: {epsilon: 0.1, stop_rule: position, keep_turn_direction: true}}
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
