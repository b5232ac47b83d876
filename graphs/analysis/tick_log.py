"""TickLog: a privileged sink that writes, every tick, what the goal matcher reported (matcher.match)
beside where the agent really was (sim.ground_truth), one CSV file per episode.

Why: the judge reports only an episode's end and its closest approach; asking why FeudalNav passes
within 1 m of the goal and does not stop needs the matcher's confidence and goal estimate at every
pose (tools/analysis/near_misses.py reads these files). Nothing reads its output, so the agent runs
exactly as without it (tests/python/test_tick_log.py checks the results are equal).

Files: DIR/episode-<id>.csv, <id> the episode index as bench and `feudalnav run` number it (the
`episode` of results.jsonl). An episode is written to episode-<id>.csv.part and renamed when its
last tick (ground truth `finished`) is written, so a run killed midway leaves no short .csv, and a
resumed bench writes the episode again whole. One file per episode also keeps pipelines apart.
"""
import os

from feudalnav.actor import Actor, Input, Param

__all__ = ["TickLog", "COLUMNS"]

# The CSV header. Match (empty when the matcher has sent nothing yet): confidence, inliers, seen
# (confidence > beta), located (the matcher estimated the goal camera's position), goal_forward /
# goal_right (that estimate, metres ahead / right of the agent), match_depth (depth at the matched
# keypoints' mean, 0 = none), match_tick (the tick the match is of). Ground truth: px py pz yaw (the
# agent's pose; yaw in radians, forward = (-sin yaw, 0, -cos yaw)), gx gy gz (the goal), euclidean
# and geodesic (metres to the goal), actions (taken so far), stopped, finished. Poses are rounded to
# 0.1 mm and 1e-5 rad, distances to 0.1 mm, as in the probe whose numbers the docs cite.
COLUMNS = ["episode", "tick", "confidence", "inliers", "seen", "located", "goal_forward", "goal_right",
           "match_depth", "match_tick", "px", "py", "pz", "yaw", "gx", "gy", "gz", "euclidean", "geodesic",
           "actions", "stopped", "finished"]


class TickLog(Actor):
    """privileged sink: one CSV row a tick of matcher.match and sim.ground_truth, a file per episode"""

    agent = False
    privileged_sink = True  # it reads ground truth; it writes no port, so nothing reaches the agent
    match = Input("fn::GoalMatch")
    ground_truth = Input("fn::GroundTruth")
    dir = Param("results/tick-log", "directory of the episode-<id>.csv files (relative: to the working directory)")

    def configure(self):
        os.makedirs(self.dir, exist_ok=True)
        self._file = None

    def reset(self, episode):
        self._end()
        self._path = os.path.join(self.dir, f"episode-{episode.id}.csv")
        self._file = open(self._path + ".part", "w")
        self._file.write(",".join(COLUMNS) + "\n")
        self._id = episode.id

    def fire(self, ctx):
        m, g = self.match.latest(), self.ground_truth.latest()
        if g is None or self._file is None:
            return
        if m is None:
            match = [""] * 8
        else:
            match = [f"{m.confidence:.5f}", m.inliers, int(m.seen), int(m.located), f"{m.goal_forward:.4f}",
                     f"{m.goal_right:.4f}", f"{m.depth:.3f}", m.stamp.tick]
        truth = [f"{g.position[0]:.4f}", f"{g.position[1]:.4f}", f"{g.position[2]:.4f}", f"{g.yaw:.5f}",
                 f"{g.goal_position[0]:.4f}", f"{g.goal_position[1]:.4f}", f"{g.goal_position[2]:.4f}",
                 f"{g.euclidean_to_goal:.4f}", f"{g.geodesic_to_goal:.4f}", g.actions, int(g.stopped),
                 int(g.finished)]
        self._file.write(",".join(map(str, [self._id, ctx.tick] + match + truth)) + "\n")
        if g.finished:  # the episode's last tick: the file is complete
            self._file.close()
            self._file = None
            os.replace(self._path + ".part", self._path)

    def close(self):
        self._end()

    def _end(self):
        """an episode that ended without its finished tick keeps its .part file"""
        if self._file is not None:
            self._file.close()
            self._file = None
