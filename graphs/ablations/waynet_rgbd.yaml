# Ablation (paper, Table 2): no high-level manager, WayNet on RGB-D.
# Agent actors (matcher, hlm, mlm, worker) see RGB, depth and the goal image
# only; the validator refuses any wiring of ground truth into them.
# The matcher locates the goal camera by PnP once it sees the goal: the waypoint
# heads for that position and the worker stops within 0.5 m of it (docs/AGENT.md,
# "Goal position"); graphs/ablations/paper_stop_rule.yaml keeps the paper's rule.
name: waynet_rgbd
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  mlm:     {type: WayNet, clock: {every: 2}, params: {model: models/waynet-rgbd.pt, variant: rgbd}}
  worker:  {type: Worker, params: {epsilon: 0.1, stop_rule: position}}
  judge:   {type: ImageGoalJudge}
connect:
  - sim.rgb -> [matcher.rgb, mlm.rgb, worker.rgb]
  - sim.depth -> [matcher.depth, mlm.depth]
  - sim.goal -> matcher.goal
  - matcher.match -> [mlm.goal, worker.goal]
  - mlm.waypoint -> worker.waypoint
  - {from: worker.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
