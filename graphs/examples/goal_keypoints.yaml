# How visible an episode set's goals are to the keypoint matcher: one tick per
# episode, in which the GoalMatcher describes the goal image. Each episode's
# result gets goal_keypoints (ORB keypoints on the goal image) and view_cue
# (1 when the goal has few enough keypoints for the second goal cue to be in
# use; docs/AGENT.md, "The second goal cue").
#   feudalnav run graphs/examples/goal_keypoints.yaml --episodes 600 \
#     --set sim.episodes=data/episodes/test-100 --out goal_keypoints.jsonl
name: goal_keypoints
max_ticks: 1
actors:
  sim:     {type: ImageGoalSim, params: {episodes: data/episodes/test-14}}
  matcher: {type: GoalMatcher, params: {detector: orb, view_cue: true}}
  agent:   {type: RandomAgent}
connect:
  - sim.rgb -> [matcher.rgb, agent.rgb]
  - sim.depth -> matcher.depth
  - sim.goal -> matcher.goal
  - {from: agent.action, to: sim.action, delay: 1}
