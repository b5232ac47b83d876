# Ablation (paper, Table 2): no high-level manager, WayNet on RGB-D.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
name: waynet_rgbd
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd.pt, variant: rgbd}}
  worker:  {type: Worker, params: {epsilon: 0.1}}
  judge:   {type: ImageGoalJudge}
connect:
  - sim.rgb -> [matcher.rgb, mlm.rgb, worker.rgb]
  - sim.depth -> [matcher.depth, mlm.depth]
  - sim.goal -> matcher.goal
  - matcher.match -> [mlm.goal, worker.goal]
  - mlm.waypoint -> worker.waypoint
  - {from: worker.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
