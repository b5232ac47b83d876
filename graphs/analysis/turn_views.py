"""The turn-in-place experiment's actors (tools/analysis/turn_in_place.py, graphs/analysis/turn_in_place.yaml):
Views plays rendered views into the GoalMatcher, one a tick; HeadingCount reports, per episode, on
how many of them the matcher saw and located the goal."""
import json

import cv2
import numpy as np

from feudalnav.actor import Actor, Input, Output, Param

__all__ = ["Views", "HeadingCount"]


def _rgb(path):
    return np.ascontiguousarray(cv2.cvtColor(cv2.imread(path, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB))


def _depth(path):  # `feudalnav render --depth16`: millimetres -> metres, as the simulator's depth
    return np.ascontiguousarray((cv2.imread(path, cv2.IMREAD_UNCHANGED).astype(np.float32) / 1000.0)[:, :, None])


class Views(Actor):
    """source: episode i plays case i of the manifest, the goal image once, a view a tick, then ends"""

    manifest = Param("cases.json", "JSON: a list of cases {goal: PNG, views: [[rgb PNG, depth PNG], ...]} (turn_in_place.py sets it)")
    rgb = Output("fn::Image")
    depth = Output("fn::Image")
    goal = Output("fn::Image")

    def configure(self):
        self._cases = json.load(open(self.manifest))

    def reset(self, episode):
        self._case = self._cases[episode.id]

    def fire(self, ctx):
        views = self._case["views"]
        if ctx.tick == 0:
            self.goal.write(_rgb(self._case["goal"]))
        rgb, depth = views[min(ctx.tick, len(views) - 1)]
        self.rgb.write(_rgb(rgb))
        self.depth.write(_depth(depth))
        if ctx.tick >= len(views) - 1:
            ctx.end_episode("done")


class HeadingCount(Actor):
    """sink: reports the views the matcher saw the goal on (seen), located it on (located), and
    located it within 1 m and 0.5 m on (within_1, within_05), and its best confidence (max_conf)"""

    match = Input("fn::GoalMatch")

    def reset(self, episode):
        self._n = dict(seen=0, located=0, within_1=0, within_05=0, max_conf=0.0)

    def fire(self, ctx):
        m = self.match.latest()
        if m is None or m.stamp.tick != ctx.tick:  # only the match of this tick's view
            return
        est = float(np.hypot(m.goal_forward, m.goal_right))
        n = self._n
        n["seen"] += bool(m.seen)
        n["located"] += bool(m.located)
        n["within_1"] += bool(m.located) and est <= 1.0
        n["within_05"] += bool(m.located) and est <= 0.5
        n["max_conf"] = max(n["max_conf"], float(m.confidence))
        for k, v in n.items():
            ctx.report(k, v)
