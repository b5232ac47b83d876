# A random agent: uniformly random moves, stop with probability 0.01 a tick.
name: random
max_ticks: 510
actors:
  sim:    {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  agent:  {type: RandomAgent}
  judge:  {type: ImageGoalJudge}
connect:
  - sim.rgb -> agent.rgb
  - {from: agent.action, to: sim.action, delay: 1}
  - sim.ground_truth -> judge.ground_truth
