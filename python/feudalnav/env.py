"""The image-goal task as an environment with the Gymnasium API's shape (no gymnasium needed).

    env = feudalnav.ImageGoalEnv(episodes="data/episodes/test-5-of-100")
    obs, info = env.reset(seed=1)
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            print(info["success"], info["spl"]); break

Underneath is a FeudalNav graph: the simulator (ImageGoalSim), the judge (ImageGoalJudge) and two
Python actors of this module, one handing the observations to Python and its actions back (an agent
actor: it sees RGB, depth and the goal image only), one reading the ground truth for the reward and
`info` (a privileged sink, as the judge is). So an episode is what `feudalnav run` and `bench` make
of it, with the same seeds, the same rules (500 actions, stop) and the same judge.
"""
import gzip
import itertools
import json
import os
import queue
import shutil
import subprocess
import tempfile
import threading

import numpy as np

from .actor import Actor, Input, Output, Param

__all__ = ["ImageGoalEnv", "VectorEnv"]

STOP, FORWARD, TURN_LEFT, TURN_RIGHT = 0, 1, 2, 3
_ENVS = {}  # id -> ImageGoalEnv, for the actors of its graph
_IDS = itertools.count(1)

_GRAPH = """\
name: image_goal_env
max_ticks: {max_ticks}
actors:
  sim:    {{type: ImageGoalSim, params: {{episodes: {episodes}, width: {width}, height: {height}, max_actions: {max_actions}}}}}
  policy: {{type: "python:feudalnav.env.PolicyBridge", params: {{env: {env}}}}}
  truth:  {{type: "python:feudalnav.env.TruthBridge", params: {{env: {env}}}}}
  judge:  {{type: ImageGoalJudge}}
connect:
  - sim.rgb -> policy.rgb
  - sim.depth -> policy.depth
  - sim.goal -> policy.goal
  - {{from: policy.action, to: sim.action, delay: 1}}
  - sim.ground_truth -> [truth.ground_truth, judge.ground_truth]
  - truth.read -> policy.truth_read
"""


class PolicyBridge(Actor):
    """agent: hands each observation to a Python ImageGoalEnv and writes the action it is given"""

    agent = True
    env = Param(0, "the ImageGoalEnv's id")
    rgb = Input("fn::Image")
    depth = Input("fn::Image")
    goal = Input("fn::Image")
    # Only the tick, from the truth's bridge: it orders that bridge first in every tick, so the
    # step's ground truth is in before this actor waits for the next action.
    truth_read = Input("fn::Scalar", optional=True)
    action = Output("fn::Action")

    def fire(self, ctx):
        env = _ENVS[self.env]
        env._observations.put((ctx.tick, {"rgb": self.rgb.latest(), "depth": self.depth.latest()[:, :, 0],
                                          "goal": self.goal.latest()}))
        code = env._actions.get()
        if code is None:  # reset() or close() before the episode's end
            ctx.end_episode("reset")
            code = STOP
        self.action.write(code=code)


class TruthBridge(Actor):
    """privileged sink: the ground truth an ImageGoalEnv scores steps with (reward, end, oracle)"""

    privileged_sink = True
    env = Param(0, "the ImageGoalEnv's id")
    ground_truth = Input("fn::GroundTruth")
    read = Output("fn::Scalar")

    def fire(self, ctx):
        g = self.ground_truth.latest()
        _ENVS[self.env]._truths.put((ctx.tick, g))
        self.read.write(value=float(ctx.tick))


def _count_episodes(directory):
    files = sorted(f for f in os.listdir(directory) if f.endswith(".json.gz"))
    if not files:
        raise ValueError(f"{directory}: no episode files (*.json.gz); make some with feudalnav gen-episodes")
    total = 0
    for f in files:
        with gzip.open(os.path.join(directory, f), "rt", encoding="utf-8") as fh:
            total += len(json.load(fh).get("episodes", []))
    return total


def _feudalnav_command():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "feudalnav")
    return os.environ.get("FEUDALNAV") or (here if os.path.exists(here) else shutil.which("feudalnav"))


class ImageGoalEnv:
    """One image-goal episode at a time, stepped from Python.

    episodes: an NRNS episode directory (as `feudalnav gen-episodes` writes), or split= ("train",
    "val", "test", ...) with per_category= to make (once) data/episodes/SPLIT-N, as bench does.
    Observations: {"rgb": (H, W, 3) uint8, "depth": (H, W) float32 metres, "goal": (H, W, 3) uint8},
    read-only arrays over the simulator's messages. Actions: STOP 0, FORWARD 1, TURN_LEFT 2,
    TURN_RIGHT 3. Reward: the metres of geodesic distance to the goal the step gained. `terminated`:
    the agent stopped; `truncated`: the action budget ran out. When an episode ends, `info` holds
    the judge's NRNS metrics (success, spl, distance_to_goal, path_length, shortest_length,
    actions, category). Every step's info has `oracle_action`, the shortest-path follower's next
    action: ground truth, for baselines and tests, not for an agent. reset(seed=) fixes the
    episodes' seeds (as `feudalnav run --seed`); options={"episode": i} picks episode i, else
    episodes come in order (`first`, then every `stride`-th: VectorEnv's split)."""

    observation_keys = ("rgb", "depth", "goal")
    actions = {"stop": STOP, "move_forward": FORWARD, "turn_left": TURN_LEFT, "turn_right": TURN_RIGHT}

    def __init__(self, episodes=None, split=None, per_category=1, width=640, height=480, max_actions=500, seed=1,
                 first=0, stride=1):
        from . import Graph  # the C++ core, imported only when an environment is made
        if (episodes is None) == (split is None):
            raise ValueError("give episodes= (a directory) or split= (with per_category=)")
        if split is not None:
            episodes = os.path.join("data", "episodes", f"{split}-{int(per_category)}")
            if not os.path.isdir(episodes):
                command = _feudalnav_command()
                if not command:
                    raise RuntimeError("making episodes needs the feudalnav command (set FEUDALNAV=path)")
                subprocess.run([command, "gen-episodes", "--split", split, "--per-category", str(int(per_category)),
                                "--out", episodes], check=True, capture_output=True)
        if not os.path.isdir(episodes):
            raise ValueError(f"{episodes}: no such episode directory")
        self.episodes, self.count = episodes, _count_episodes(episodes)
        self.width, self.height, self.max_actions, self.seed = int(width), int(height), int(max_actions), int(seed)
        self._id = next(_IDS)
        _ENVS[self._id] = self
        self._dir = tempfile.TemporaryDirectory(prefix="feudalnav-env-")
        path = os.path.join(self._dir.name, "env.yaml")
        with open(path, "w") as f:
            f.write(_GRAPH.format(episodes=json.dumps(os.path.abspath(episodes)), width=self.width,
                                  height=self.height, max_actions=self.max_actions, max_ticks=self.max_actions + 10,
                                  env=self._id))
        self._graph = Graph.load(path)
        self._next, self._stride = int(first), int(stride)
        self._thread = None
        self._result = None

    # --- the run of one episode, on a thread of its own ------------------------------------------
    def _start(self, index):
        self._observations, self._truths, self._actions = queue.Queue(), queue.Queue(), queue.Queue()
        self._result, self._error = None, None

        def run():
            try:
                self._graph.run(ids=[index], seed=self.seed, threads=1, pipelines=1, on_result=self._finished)
            except Exception as e:  # noqa: BLE001 - handed to the caller of step()
                self._error = e

        self._thread = threading.Thread(target=run, name=f"feudalnav-env-{self._id}", daemon=True)
        self._thread.start()

    def _finished(self, record):
        self._result = record

    def _wait(self, q):
        while True:
            try:
                return q.get(timeout=0.05)
            except queue.Empty:
                if not self._thread.is_alive():
                    if self._error is not None:
                        raise RuntimeError(f"the episode's run stopped: {self._error}") from self._error
                    if self._result is not None and self._result.get("status") != "ok":
                        raise RuntimeError(f"episode {self._result.get('episode')} failed: {self._result.get('error')}")
                    raise RuntimeError("the episode ended without an observation")

    def _stop_episode(self):
        if self._thread is not None and self._thread.is_alive():
            self._actions.put(None)
            self._thread.join()
        self._thread = None

    def _receive(self):
        tick, obs = self._wait(self._observations)
        tick_truth, truth = self._wait(self._truths)
        assert tick == tick_truth, (tick, tick_truth)
        return obs, truth

    # --- the Gymnasium-shaped API ------------------------------------------------------------------
    def reset(self, seed=None, options=None):
        """Starts an episode; returns (obs, info) with info {"episode", "tick", "oracle_action"}."""
        self._stop_episode()
        if seed is not None:
            self.seed = int(seed)
        options = options or {}
        if "episode" in options:
            index = int(options["episode"])
            if not 0 <= index < self.count:
                raise ValueError(f"episode {index} is not among the {self.count} of {self.episodes}")
        else:
            index = self._next % self.count
            self._next += self._stride
        self._start(index)
        obs, truth = self._receive()
        self._index, self._geodesic = index, truth.geodesic_to_goal
        return obs, {"episode": index, "tick": 0, "oracle_action": truth.oracle_action}

    def _send(self, action):
        if self._thread is None:
            raise RuntimeError("call reset() before step()")
        code = int(action)
        if code not in (STOP, FORWARD, TURN_LEFT, TURN_RIGHT):
            raise ValueError(f"action {action!r} is not 0 (stop), 1 (forward), 2 (turn left) or 3 (turn right)")
        self._actions.put(code)

    def _step_result(self):
        obs, truth = self._receive()
        reward = self._geodesic - truth.geodesic_to_goal
        self._geodesic = truth.geodesic_to_goal
        info = {"episode": self._index, "tick": truth.stamp.tick, "oracle_action": truth.oracle_action}
        terminated, truncated = bool(truth.stopped), bool(truth.finished and not truth.stopped)
        if truth.finished:
            self._actions.put(STOP)  # the last tick's action is never taken
            self._thread.join()
            self._thread = None
            if self._result is None or self._result.get("status") != "ok":
                raise RuntimeError(f"episode {self._index} failed: {(self._result or {}).get('error')}")
            info.update(self._result["numbers"])
            info.update(self._result.get("texts", {}))
        return obs, float(reward), terminated, truncated, info

    def step(self, action):
        """Takes one action; returns (obs, reward, terminated, truncated, info)."""
        self._send(action)
        return self._step_result()

    def close(self):
        self._stop_episode()
        _ENVS.pop(self._id, None)
        self._dir.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class VectorEnv:
    """n ImageGoalEnvs stepped together, each on its own pipeline and thread (the simulators render
    in parallel; Python waits without the GIL). Environment i takes episodes i, i + n, i + 2n, ...
    An environment whose episode ends starts its next at once: its observation and info are then
    the next episode's first, with the ended episode's last info (its metrics) under "final_info"
    and its last observation under "final_observation", as Gymnasium's do. Observations are
    stacked: {"rgb": (n, H, W, 3), ...} (a copy, unlike one environment's)."""

    def __init__(self, n, **kwargs):
        if int(n) < 1:
            raise ValueError("a VectorEnv needs at least 1 environment")
        self.envs = [ImageGoalEnv(first=i, stride=int(n), **kwargs) for i in range(int(n))]

    @staticmethod
    def _stack(observations):
        return {k: np.stack([o[k] for o in observations]) for k in ImageGoalEnv.observation_keys}

    def reset(self, seed=None, options=None):
        results = [e.reset(seed=seed, options=options) for e in self.envs]
        return self._stack([r[0] for r in results]), [r[1] for r in results]

    def step(self, actions):
        actions = list(actions)
        if len(actions) != len(self.envs):
            raise ValueError(f"{len(actions)} actions for {len(self.envs)} environments")
        for e, a in zip(self.envs, actions):
            e._send(a)
        observations, rewards, terminated, truncated, infos = [], [], [], [], []
        for e in self.envs:
            obs, reward, term, trunc, info = e._step_result()
            if term or trunc:  # as Gymnasium's vector environments: the next episode's start
                final_obs, final_info = obs, info
                obs, info = e.reset()
                info.update(final_observation=final_obs, final_info=final_info)
            observations.append(obs)
            rewards.append(reward)
            terminated.append(term)
            truncated.append(trunc)
            infos.append(info)
        return self._stack(observations), np.array(rewards), np.array(terminated), np.array(truncated), infos

    def close(self):
        for e in self.envs:
            e.close()
