"""Actors written in Python (`type: python:module.Class`, feudalnav.actor) inside FeudalNav graphs:
the NumPy DepthWaypoint gives the C++ one's actions bit for bit; a Python actor is validated like
any actor at the graph's file:line; its exception fails that episode only, with its traceback;
ctx.rng fixes a run whatever the threads; images reach it without a copy; the feudalnav command
runs the same graphs. Run by ctest with PYTHONPATH=build/python, FEUDALNAV=the binary,
FEUDALNAV_ROOT=the checkout."""
import json
import os
import struct
import subprocess
import tempfile
import textwrap
import unittest

import feudalnav
from feudalnav.messages import MessageTypes
from house_episodes import one_house_episodes

F = os.environ["FEUDALNAV"]
ROOT = os.environ["FEUDALNAV_ROOT"]
TWIN = os.path.join(ROOT, "graphs/baselines/feudal_depth_twin.yaml")
TWIN_NUMPY = os.path.join(ROOT, "graphs/examples/python/twin_numpy.yaml")
WAYNET_RGBD = os.path.join(ROOT, "graphs/ablations/waynet_rgbd.yaml")
WAYNET_TORCH = os.path.join(ROOT, "graphs/examples/python/waynet_rgbd_torch.yaml")

ACTORS = '''
import numpy as np
from feudalnav.actor import Actor, Input, Output, Param

class Add(Actor):
    """adds `by` to every value; raises on the episode `fail_on`"""
    value = Input("fn::Scalar")
    sum = Output("fn::Scalar")
    by = Param(1.0, "what is added", range=(-10, 10))
    fail_on = Param(-1, "episode id that raises")

    def fire(self, ctx):
        if ctx.episode.id == self.fail_on:
            raise ValueError(f"episode {ctx.episode.id} refused")
        self.sum.write(value=self.value.latest().value + self.by)

class Noise(Actor):
    """reports the sum of ctx.rng draws"""
    value = Input("fn::Scalar")
    def reset(self, episode):
        self.total = 0.0
    def fire(self, ctx):
        self.total += ctx.rng.random()
        ctx.report("noise", self.total)

class Ticks(Actor):
    """reports the ticks it fired on; its own clock is every 3 ticks from tick 1"""
    clock = {"every": 3, "offset": 1}
    value = Input("fn::Scalar")
    def reset(self, episode):
        self.ticks = []
    def fire(self, ctx):
        self.ticks.append(ctx.tick)
        ctx.report(ctx.name + ".ticks", ",".join(map(str, self.ticks)))

class BadClock(Actor):
    clock = {"every": 0}
    def fire(self, ctx):
        pass

class Needs(Actor):
    """a parameter without default"""
    value = Input("fn::Scalar")
    model = Param(type=str, required=True, help="weights file")
    def fire(self, ctx):
        pass

class SeesFrames(Actor):
    """reports where its frame's pixels are and whether it may write them"""
    frame = Input("fn::Image")
    def fire(self, ctx):
        a = self.frame.latest()
        ctx.report(ctx.name + ".address", a.__array_interface__["data"][0])
        ctx.report(ctx.name + ".writeable", float(a.flags.writeable))
        ctx.report(ctx.name + ".shape", "x".join(str(n) for n in a.shape))

class Cheater(Actor):
    """an agent actor reading ground truth"""
    agent = True
    truth = Input("fn::GroundTruth")
    def fire(self, ctx):
        pass

class OddPort(Actor):
    """a port of a type nobody registers"""
    value = Input("fn::NoSuchType")
    def fire(self, ctx):
        pass
'''


def without_times(records):
    return sorted(({k: v for k, v in r.items() if k not in ("wall_seconds", "pipeline")} for r in records),
                  key=lambda r: r["episode"])


class PythonActors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        with open(os.path.join(cls.dir, "my_actors.py"), "w") as f:
            f.write(ACTORS)
        cls.eps = one_house_episodes(cls.dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def graph(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def test_the_numpy_twin_gives_the_cpp_twins_actions_bit_for_bit(self):
        small = {"sim.episodes": self.eps, "sim.width": 160, "sim.height": 120}
        cpp = feudalnav.Graph.load(TWIN, set=small).run(episodes=6, seed=1, threads=2, pipelines=2, digest=True)
        numpy = feudalnav.Graph.load(TWIN_NUMPY, set=small)
        self.assertEqual(numpy.actors["mlm"], "python:depth_waypoint.DepthWaypoint")
        mine = numpy.run(episodes=6, seed=1, threads=2, pipelines=2, digest=True)
        self.assertEqual([r["status"] for r in mine], ["ok"] * 6)
        for a, b in zip(without_times(cpp), without_times(mine)):
            self.assertEqual(a["digests"], b["digests"], f"episode {a['episode']}")  # every channel's bytes
            self.assertEqual(a["numbers"]["actions"], b["numbers"]["actions"])
        self.assertGreater(sum(r["numbers"]["actions"] for r in mine), 6 * 10)  # the episodes did walk

    def test_pytorch_runs_the_bundled_waynet_as_the_cpp_actor_does(self):
        # The model path in the graph is relative to the checkout, as the command's are.
        small = {"sim.episodes": self.eps, "sim.width": 160, "sim.height": 120}
        here = os.getcwd()
        os.chdir(ROOT)
        try:
            cpp = feudalnav.Graph.load(WAYNET_RGBD, set=small).run(episodes=6, seed=1, threads=2, digest=True)
            torch = feudalnav.Graph.load(WAYNET_TORCH, set=small)
            self.assertEqual(torch.actors["mlm"], "python:torch_waynet.TorchWayNet")
            mine = torch.run(episodes=6, seed=1, threads=2, pipelines=2, digest=True)
        finally:
            os.chdir(here)
        self.assertEqual([r["status"] for r in mine], ["ok"] * 6, [r["error"] for r in mine])
        for a, b in zip(without_times(cpp), without_times(mine)):
            self.assertEqual(a["digests"], b["digests"], f"episode {a['episode']}")

    def test_a_python_actor_is_validated_at_the_graphs_lines(self):
        bad = self.graph("bad.yaml", """\
            actors:
              source: {type: Counter}
              add:    {type: "python:my_actors.Add", params: {by: 20, byy: 1}}
              needs:  {type: "python:my_actors.Needs"}
              frames: {type: "python:my_actors.SeesFrames"}
              gone:   {type: "python:no_such_module.Thing"}
              odd:    {type: "python:my_actors.OddPort"}
              nope:   {type: "python:my_actors.Nope"}
            connect:
              - source.count -> [add.value, needs.value, frames.frame]
            """)
        problems = feudalnav.validate(bad)
        text = "\n".join(str(d) for d in problems)
        self.assertTrue(all(d.file == bad for d in problems), text)
        by_line = {}
        for d in problems:
            by_line.setdefault(d.line, []).append(d.message)
        self.assertTrue(any("parameter 'by'" in m and "outside [-10, 10]" in m for m in by_line[3]), text)
        self.assertTrue(any("has no parameter 'byy'" in m for m in by_line[3]), text)
        self.assertTrue(any("needs parameter 'model'" in m for m in by_line[4]), text)
        self.assertTrue(any("cannot import module 'no_such_module'" in m and self.dir in m for m in by_line[6]), text)
        self.assertTrue(any("fn::NoSuchType" in m for m in by_line[7]), text)
        self.assertTrue(any("has no class 'Nope'" in m for m in by_line[8]), text)
        self.assertTrue(any("type mismatch" in m and "frames.frame reads fn::Image" in m for m in by_line[10]), text)
        cli = subprocess.run([F, "validate", bad], capture_output=True, text=True)
        self.assertEqual(cli.returncode, 1)
        self.assertEqual([str(d) for d in problems], cli.stderr.strip().split("\n"))

    def test_the_privileged_channel_audit_applies(self):
        cheat = self.graph("cheat.yaml", f"""\
            actors:
              sim:   {{type: ImageGoalSim, params: {{episodes: {self.eps}, width: 64, height: 48}}}}
              cheat: {{type: "python:my_actors.Cheater"}}
            connect:
              - sim.ground_truth -> cheat.truth
            """)
        problems = feudalnav.validate(cheat)
        self.assertTrue(any(d.line == 5 and "privileged" in d.message and "cheat" in d.message for d in problems),
                        "\n".join(str(d) for d in problems))

    def test_an_exception_fails_that_episode_with_its_traceback_and_the_others_go_on(self):
        g = self.graph("fails.yaml", """\
            max_ticks: 5
            actors:
              source: {type: Counter}
              add:    {type: "python:my_actors.Add", params: {by: 2.5, fail_on: 1}}
              sum:    {type: Accumulator}
            connect:
              - source.count -> add.value
              - add.sum -> sum.value
            """)
        results = without_times(feudalnav.Graph.load(g).run(episodes=3, seed=1, threads=2))
        self.assertEqual([r["status"] for r in results], ["ok", "failed", "ok"])
        error = results[1]["error"]
        self.assertIn("Python actor 'add' (python:my_actors.Add)", error)
        self.assertIn("Traceback", error)
        self.assertIn("ValueError: episode 1 refused", error)
        self.assertIn("my_actors.py", error)
        # The values went through Python: counts 0..4 plus 2.5 each.
        self.assertAlmostEqual(results[0]["numbers"]["sum.sum"], sum(range(5)) + 5 * 2.5)

    def test_ctx_rng_fixes_a_run_whatever_the_threads(self):
        g = self.graph("noise.yaml", """\
            max_ticks: 20
            actors:
              source: {type: Counter}
              noise:  {type: "python:my_actors.Noise"}
            connect:
              - source.count -> noise.value
            """)
        graph = feudalnav.Graph.load(g)
        one = without_times(graph.run(episodes=6, seed=3, threads=1))
        many = without_times(graph.run(episodes=6, seed=3, threads=2, pipelines=3))
        other = without_times(graph.run(episodes=6, seed=4, threads=1))
        self.assertEqual(one, many)
        noise = [r["numbers"]["noise"] for r in one]
        self.assertEqual(len(set(noise)), 6)  # each episode its own stream
        self.assertNotEqual(noise, [r["numbers"]["noise"] for r in other])

    def test_a_class_declares_its_clock_and_the_graph_may_replace_it(self):
        g = self.graph("ticks.yaml", """\
            max_ticks: 8
            actors:
              source: {type: Counter}
              own:    {type: "python:my_actors.Ticks"}
              graphs: {type: "python:my_actors.Ticks", clock: {every: 2}}
            connect:
              - source.count -> [own.value, graphs.value]
            """)
        texts = feudalnav.Graph.load(g).run(episodes=1, seed=1, threads=1)[0]["texts"]
        self.assertEqual(texts["own.ticks"], "1,4,7")
        self.assertEqual(texts["graphs.ticks"], "0,2,4,6")
        bad = self.graph("badclock.yaml", """\
            actors:
              x: {type: "python:my_actors.BadClock"}
            """)
        problems = feudalnav.validate(bad)
        self.assertTrue(any(d.line == 2 and "BadClock.clock: every is an int >= 1" in d.message for d in problems),
                        "\n".join(str(d) for d in problems))

    def test_images_reach_python_without_a_copy_and_read_only(self):
        g = self.graph("frames.yaml", """\
            max_ticks: 3
            actors:
              camera: {type: FrameSource, params: {width: 64, height: 48, channels: 3}}
              a:      {type: "python:my_actors.SeesFrames"}
              b:      {type: "python:my_actors.SeesFrames"}
            connect:
              - camera.frame -> [a.frame, b.frame]
            """)
        for r in feudalnav.Graph.load(g).run(episodes=2, seed=1, threads=1):
            n, t = r["numbers"], r["texts"]
            self.assertEqual((t["a.shape"], t["b.shape"]), ("48x64x3", "48x64x3"))
            self.assertEqual((n["a.writeable"], n["b.writeable"]), (0.0, 0.0))
            # Both readers of the last frame see its pixels at one address: the message's own.
            self.assertEqual(n["a.address"], n["b.address"])

    def test_the_command_runs_a_python_actor(self):
        out = os.path.join(self.dir, "cli.jsonl")
        cli = subprocess.run([F, "run", TWIN_NUMPY, "--episodes", "2", "--seed", "1", "--threads", "2", "--digest",
                              "--set", f"sim.episodes={self.eps}", "--set", "sim.width=160", "--set", "sim.height=120",
                              "--out", out, "--quiet"], capture_output=True, text=True)
        self.assertEqual(cli.returncode, 0, cli.stderr)
        mine = feudalnav.Graph.load(TWIN_NUMPY, set={"sim.episodes": self.eps, "sim.width": 160, "sim.height": 120})
        with open(out) as f:
            theirs = [json.loads(line) for line in f]
        self.assertEqual([r["digests"] for r in without_times(theirs)],
                         [r["digests"] for r in without_times(mine.run(episodes=2, seed=1, threads=1, digest=True))])


class MessagesFromTheIdl(unittest.TestCase):
    SCHEMA = """
        module fn {
          struct Stamp { uint64 episode; uint32 tick; };
          // a comment
          struct Mixed { Stamp stamp; boolean flag; double d; octet raw[4]; string name;
                         sequence<uint64, 8> ids; sequence<uint8> data; float f; };
        };
    """

    def test_round_trip_and_layout(self):
        types = MessageTypes(self.SCHEMA)
        Mixed = types["fn::Mixed"]
        m = Mixed(flag=True, d=2.5, raw=[1, 2, 3, 4], name="ab", ids=[7, 9], data=b"\x01\x02\x03", f=0.5)
        b = types.encode(m)
        self.assertEqual(types.decode("fn::Mixed", b), m)
        # XCDR2: the stamp (8 + 4), a bool at 12, then the double aligned to 4 (at 16), not to 8 (24).
        self.assertEqual(b[12], 1)
        self.assertEqual(b[16:24], struct.pack("<d", 2.5))
        with self.assertRaises(TypeError):
            Mixed(nope=1)
        with self.assertRaises(ValueError):
            types.decode("fn::Mixed", b[:20])


if __name__ == "__main__":
    unittest.main(verbosity=1)
