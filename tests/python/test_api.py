"""The Python module against the command line: the same diagnostics as `feudalnav validate`, the
same results as `feudalnav run` (field for field, digests included), seeds that fix a run whatever
the threads, a simulator graph end to end, and results files cut short by a kill.
Run by ctest with PYTHONPATH=build/python, FEUDALNAV=the binary, FEUDALNAV_ROOT=the checkout."""
import collections
import json
import os
import subprocess
import sys
import tempfile
import unittest

import feudalnav

from house_episodes import one_house_episodes

F = os.environ["FEUDALNAV"]
ROOT = os.environ["FEUDALNAV_ROOT"]
COUNTERS = os.path.join(ROOT, "graphs/examples/counter_chain.yaml")


def without_times(records):
    """The records by episode, without what depends on the machine: time and which pipeline ran it."""
    return sorted(({k: v for k, v in r.items() if k not in ("wall_seconds", "pipeline")} for r in records),
                  key=lambda r: r["episode"])


class ThePythonModule(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_validate_returns_the_diagnostics_the_command_prints(self):
        bad = self.write("bad.yaml", "actors:\n  a: {type: Counter, params: {stepp: 2}}\n  b: {type: Accumulator}\n"
                                     "connect:\n  - a.count -> b.valu\n")
        problems = feudalnav.validate(bad)
        cli = subprocess.run([F, "validate", bad], capture_output=True, text=True)
        self.assertEqual(cli.returncode, 1)
        self.assertEqual([str(d) for d in problems], cli.stderr.strip().split("\n"))
        first = problems[0]
        self.assertEqual((first.file, first.line, first.column), (bad, 2, 31))
        self.assertIn("has no parameter 'stepp'", first.message)
        self.assertEqual(first.fix, "did you mean 'step'?")
        self.assertEqual(feudalnav.validate(COUNTERS), [])

    def test_a_run_gives_what_the_command_writes_to_results_jsonl(self):
        graph = feudalnav.Graph.load(COUNTERS, set={"source.step": 2.5, "source.jitter": 0.1})
        self.assertEqual(graph.actors, {"source": "Counter", "fast": "Accumulator", "slow": "Accumulator"})
        mine = graph.run(episodes=3, seed=7, threads=2, digest=True)
        out = os.path.join(self.dir, "r.jsonl")
        subprocess.run([F, "run", COUNTERS, "--episodes", "3", "--seed", "7", "--threads", "2", "--digest",
                        "--set", "source.step=2.5", "--set", "source.jitter=0.1", "--out", out, "--quiet"],
                       check=True, capture_output=True)
        self.assertEqual(without_times(mine), without_times(feudalnav.read_results(out)))
        self.assertTrue(all(r["digests"] for r in mine))

    def test_a_seed_fixes_the_run_whatever_the_threads_and_pipelines(self):
        graph = feudalnav.Graph.load(COUNTERS, set={"source.jitter": 0.5})
        one = graph.run(episodes=6, seed=3, threads=1, digest=True)
        many = graph.run(episodes=6, seed=3, threads=2, pipelines=3, digest=True)
        self.assertEqual([r["digests"] for r in one], [r["digests"] for r in many])
        other = graph.run(episodes=6, seed=4, threads=1, digest=True)
        self.assertNotEqual([r["digests"] for r in one], [r["digests"] for r in other])

    def test_a_setting_the_graph_cannot_take_is_refused_with_its_place(self):
        with self.assertRaises(feudalnav.GraphError) as caught:
            feudalnav.Graph.load(COUNTERS, set={"nosuch.step": 2})
        self.assertIn("has no actor 'nosuch'", str(caught.exception))
        with self.assertRaises(feudalnav.GraphError) as caught:
            feudalnav.Graph.load(COUNTERS, set={"source.step": "fast"})
        [d] = caught.exception.diagnostics
        self.assertEqual(d.file, "set source.step")
        self.assertIn("expected a number", d.message)
        with self.assertRaises(ValueError):
            feudalnav.Graph.load(COUNTERS).run(episodes=0)

    def test_the_oracle_reaches_its_goals_in_a_generated_house(self):
        eps = one_house_episodes(self.dir)
        oracle = feudalnav.Graph.load(os.path.join(ROOT, "graphs/baselines/oracle.yaml"),
                                      set={"sim.episodes": eps, "sim.width": 64, "sim.height": 48})
        results = oracle.run(episodes=3, seed=1, threads=2)
        self.assertEqual([r["status"] for r in results], ["ok"] * 3)
        self.assertEqual([r["numbers"]["success"] for r in results], [1.0] * 3)

    def bench_config(self, out):
        eps = one_house_episodes(self.dir)
        return self.write(out + ".yaml", f"""name: tiny
episodes: {{dir: {eps}, per_category: 1}}
seed: 1
threads: 2
out: {os.path.join(self.dir, out)}
graphs:
  - {{file: {os.path.join(ROOT, "graphs/baselines/oracle.yaml")}, name: oracle, set: {{sim.width: 64, sim.height: 48}}}}
  - {{file: {os.path.join(ROOT, "graphs/baselines/random.yaml")}, name: random, set: {{sim.width: 64, sim.height: 48}}}}
maps: {{episodes: 0, videos: 0}}
intervals: {{bootstrap: 200, seed: 1}}
""")

    def test_bench_gives_the_table_the_command_writes(self):
        table = feudalnav.bench(self.bench_config("py"))
        subprocess.run([F, "bench", self.bench_config("cli"), "--quiet"], check=True, capture_output=True)
        with open(os.path.join(self.dir, "cli", "table.csv")) as a, open(os.path.join(table.out, "table.csv")) as b:
            self.assertEqual(a.read(), b.read())
        self.assertEqual(table.status, 0)
        rows = {(r["graph"], r["column"]): r for r in table}
        self.assertEqual(len(rows), 2 * 9)  # 2 graphs x (6 categories, straight, curved, all)
        self.assertEqual((rows["oracle", "all"]["episodes"], rows["oracle", "all"]["success"]), (6, 100.0))
        self.assertLessEqual(rows["random", "all"]["success_low"], rows["random", "all"]["success"])
        # Run again: every episode is on disk, so nothing runs and the table is the same.
        again = feudalnav.bench(self.bench_config("py"))
        self.assertEqual(list(again), list(table))
        try:
            import pandas  # noqa: F401
        except ImportError:
            with self.assertRaisesRegex(ImportError, "python3-pandas"):
                table.frame()
        else:
            frame = table.frame()
            self.assertEqual(len(frame), len(table))
            self.assertEqual(frame.set_index(["graph", "column"]).loc[("oracle", "all"), "success"], 100.0)

    def test_bench_refuses_a_malformed_config_with_its_place(self):
        bad = self.write("bad.yaml", "name: x\nepisodes: {dir: nowhere, per_category: 1}\ngraphs: []\nwhat: 1\n")
        with self.assertRaisesRegex(ValueError, "bad.yaml:4"):
            feudalnav.bench(bad)

    def test_a_recording_reads_back_with_its_images_as_arrays(self):
        mcap, results = os.path.join(self.dir, "run.mcap"), os.path.join(self.dir, "r.jsonl")
        subprocess.run([F, "run", os.path.join(ROOT, "graphs/examples/camera_split.yaml"), "--episodes", "2",
                        "--set", "camera.width=64", "--set", "camera.height=48", "--record", mcap, "--out", results,
                        "--quiet"], check=True, capture_output=True)
        recorded = feudalnav.read_recording(mcap)
        by_episode = {r["episode"]: r for r in feudalnav.read_results(results)}
        counts = collections.Counter((m.channel, m.stamp[0]) for m in recorded)
        for episode, r in by_episode.items():
            for channel, n in r["messages"].items():
                self.assertEqual(counts[channel, episode], n, (channel, episode))
        frames = [m for m in recorded if m.channel == "camera.frame"]
        first = frames[0].message
        self.assertEqual((first.shape, str(first.dtype), first.flags.writeable), ((48, 64, 4), "uint8", False))
        # The sink's checksum over each frame's first byte, recomputed from the arrays.
        for episode, r in by_episode.items():
            checksum = 0
            for m in sorted((m for m in frames if m.stamp[0] == episode), key=lambda m: m.stamp[1]):
                checksum = (checksum * 31 + int(m.message[0, 0, 0])) % 2**64  # the sink's uint64
            self.assertEqual(checksum % 1000003, r["numbers"]["consumer.checksum"])
        count = next(m for m in recorded if m.channel == "counter.count").message
        self.assertIsInstance(count, feudalnav.Message)
        self.assertTrue(count.type.startswith("fn::") and len(count.cdr) > 0, count)
        broken = self.write("broken.mcap", "not a recording")
        with self.assertRaisesRegex(RuntimeError, "broken.mcap"):
            feudalnav.read_recording(broken)

    def test_a_results_file_cut_short_keeps_its_whole_lines(self):
        path = self.write("cut.jsonl", json.dumps({"episode": 0, "status": "ok"}) + "\n" + '{"episode": 1, "sta')
        self.assertEqual(feudalnav.read_results(path), [{"episode": 0, "status": "ok"}])
        broken = self.write("broken.jsonl", "{not json}\n" + json.dumps({"episode": 1}) + "\n")
        with self.assertRaisesRegex(ValueError, "broken.jsonl:1: not a result record"):
            feudalnav.read_results(broken)


if __name__ == "__main__":
    sys.exit(unittest.main(verbosity=1))
