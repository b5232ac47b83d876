"""The learning-free twin's mid-level manager, DepthWaypoint, in NumPy: a Python actor.

It points at the deepest free column of the depth image: the mean depth of each column over the
middle third of rows (misses count as max_depth), smoothed over a tenth of the width; the waypoint
is that column at mid height. When even the deepest column is nearer than `clearance`, it points at
the bottom row on the deeper side (a turn). When the goal matcher sees the goal, its pixel replaces
the waypoint. graphs/examples/python/twin_numpy.yaml runs it in place of the C++ actor, and its
actions are bit-identical to the C++ one's on the same episodes (tests/python/test_actors.py): the
sums below add in the C++ actor's order, because floating-point sums in another order round
differently and a near tie between two columns would then go the other way.
"""
import numpy as np

from feudalnav.actor import Actor, Input, Output, Param


class DepthWaypoint(Actor):
    """agent (mid level, learning-free, NumPy): waypoint at the deepest free column, goal override"""

    agent = True
    clock = {"every": 2}  # t = 2 worker actions per waypoint, as the twin's graph clocks the C++ actor
    clearance = Param(0.75, "metres below which the deepest column means turn", range=(0, 100))
    steer_confidence = Param(0.0, "also head for goal matches this confident, below beta (0 = only seen goals)",
                             range=(0, 1))
    max_depth = Param(10.0, "depth a miss counts as, metres", range=(0.1, 1000))

    depth = Input("fn::Image")
    goal = Input("fn::GoalMatch", optional=True)
    waypoint = Output("fn::Waypoint")

    def fire(self, ctx):
        match = self.goal.latest()
        if match is not None and match.stamp.tick == ctx.tick and match.inliers != 0 and (
                match.seen or (self.steer_confidence > 0 and match.confidence >= self.steer_confidence)):
            self.waypoint.write(x=match.aim_x if match.located else match.x,
                                y=match.aim_y if match.located else match.y, source=1)
            return
        d = self.depth.latest()
        if d is None:
            raise RuntimeError(f"{type(self).__name__}: no depth")
        if d.dtype != np.float32 or d.ndim != 3 or d.shape[2] != 1:
            raise RuntimeError(f"expected a float depth image, got {d.dtype} of shape {d.shape}")
        z = d[:, :, 0]
        rows, cols = z.shape
        y0, y1 = rows // 3, 2 * rows // 3
        band = z[y0:y1].astype(np.float64)
        band = np.where(band > 0, np.minimum(band, self.max_depth), self.max_depth)
        column = np.zeros(cols)
        for row in band:  # row after row, as the C++ actor adds
            column += row
        column /= max(1, y1 - y0)
        half = max(1, cols // 20)
        padded = np.concatenate([np.zeros(half), column, np.zeros(half)])
        window = np.zeros(cols)
        for k in range(2 * half + 1):  # each window from its left end; the zero padding adds nothing
            window += padded[k:k + cols]
        x = np.arange(cols)
        window /= np.minimum(cols - 1, x + half) - np.maximum(0, x - half) + 1
        best, best_depth, left, right, centre = cols // 2, -1.0, 0.0, 0.0, cols // 2
        for xi, (s, c) in enumerate(zip(window.tolist(), column.tolist())):
            # Ties go to the column nearest the centre: straight ahead when all is open.
            if s > best_depth + 1e-9 or (abs(s - best_depth) <= 1e-9 and abs(xi - centre) < abs(best - centre)):
                best_depth, best = s, xi
            if xi < centre:
                left += c
            else:
                right += c
        if best_depth >= self.clearance:
            self.waypoint.write(x=float(best) + 0.5, y=float(np.float32(0.5) * np.float32(rows)), source=0)
        else:
            share = np.float32(0.2) if left >= right else np.float32(0.8)
            self.waypoint.write(x=float(share * np.float32(cols)), y=float(np.float32(0.9) * np.float32(rows)), source=0)
