# A learning-free agent on NRNS test episodes: it sees only depth, never the
# ground truth (the validator checks), and never finds the goal on purpose.
name: depth_explorer
max_ticks: 510
actors:
  sim:      {type: ImageGoalSim, params: {episodes: data/episodes/test}}
  explorer: {type: DepthExplorer, params: {stop_after: 200}}
  judge:    {type: ImageGoalJudge}
connect:
  - sim.depth -> explorer.depth
  - sim.ground_truth -> judge.ground_truth
  - {from: explorer.action, to: sim.action, delay: 1}
