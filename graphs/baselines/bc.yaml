# The paper's behaviour-cloning baseline: a ResNet-18 + GRU trained on the same
# demonstrations (models/bc.pt, `feudalnav train bc`) makes one worker-grid
# choice per observation; it stops by the worker's rule on the goal matcher's
# output (within 0.5 m of the located goal, docs/AGENT.md) and is otherwise
# blind to the goal. Agent actors see RGB, depth and the goal image only.
name: bc
max_ticks: 510
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, beta: 0.71, locate: true}}
  agent:   {type: BehaviourCloning, params: {model: models/bc.pt, stop_rule: position}}
  judge:   {type: ImageGoalJudge}
connect:
  - sim.rgb -> [matcher.rgb, agent.rgb]
  - sim.depth -> [matcher.depth, agent.depth]
  - sim.goal -> matcher.goal
  - matcher.match -> agent.goal
  - {from: agent.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
