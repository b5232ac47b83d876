# The learning-free twin of FeudalNav: the same goal matcher and worker, with
# a mid-level manager that points at the deepest free column of the depth
# image (DepthWaypoint) and the same goal override. No model files.
name: feudal_depth_twin
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  mlm:     {type: DepthWaypoint, clock: {every: 2}}
  worker:  {type: Worker, params: {epsilon: 0.1, stop_rule: position}}
  judge:   {type: ImageGoalJudge}
connect:
  - sim.rgb -> [matcher.rgb, worker.rgb]
  - sim.depth -> [matcher.depth, mlm.depth]
  - sim.goal -> matcher.goal
  - matcher.match -> [mlm.goal, worker.goal]
  - mlm.waypoint -> worker.waypoint
  - {from: worker.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
