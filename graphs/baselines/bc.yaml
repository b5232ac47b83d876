# The paper's behaviour-cloning baseline: a ResNet-18 + GRU trained on the same
# demonstrations (models/bc.pt, `feudalnav train bc`) makes one worker-grid
# choice per observation; it stops by the worker's rule on the goal matcher's
# output (within 0.5 m of the located goal, docs/AGENT.md) and is otherwise
# blind to the goal. Agent actors see RGB, depth and the goal image only.
# FeudalNav's simulator, goal matcher and judge; its three levels give way to the one network.
extends: ../feudalnav.yaml
name: bc
remove: [hlm, mlm, worker]
actors:
  agent: {type: BehaviourCloning, params: {model: models/bc.pt, stop_rule: position}}
connect:
  - sim.rgb -> agent.rgb
  - sim.depth -> agent.depth
  - matcher.match -> agent.goal
  - {from: agent.action, to: sim.action, delay: 1}
