# Goal-override ablation: the learning-free twin (graphs/baselines/feudal_depth_twin.yaml)
# whose DepthWaypoint also heads for a glimpsed goal (confidence >= 0.3, below beta):
# the twin of graphs/ablations/glimpse.yaml.
name: twin_glimpse
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  mlm:     {type: DepthWaypoint, clock: {every: 2}, params: {steer_confidence: 0.3}}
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
