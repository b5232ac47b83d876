# The shortest-path oracle on NRNS test episodes: an upper bound that reads
# ground truth (so it is not an agent). Scored by the judge.
name: oracle
max_ticks: 510
actors:
  sim:    {type: ImageGoalSim, params: {episodes: data/episodes/test}}
  oracle: {type: ShortestPathOracle}
  judge:  {type: ImageGoalJudge}
connect:
  - sim.ground_truth -> [oracle.ground_truth, judge.ground_truth]
  - {from: oracle.action, to: sim.action, delay: 1}
