"""The tick log of graphs/analysis/feudalnav_tick_log.yaml (TickLog, graphs/analysis/tick_log.py):
one CSV row a tick, per episode, whose distances are the judge's; the graph's results equal
graphs/feudalnav.yaml's (the sink changes nothing); tools/analysis/near_misses.py reads its output
and refuses, with a reason, what is not. Two short episodes (60 actions: one stops, one does not).
Run by ctest with PYTHONPATH=build/python, FEUDALNAV=the binary, FEUDALNAV_ROOT=the checkout."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

from house_episodes import one_house_episodes

F = os.environ["FEUDALNAV"]
ROOT = os.environ["FEUDALNAV_ROOT"]
WITH_LOG = os.path.join(ROOT, "graphs/analysis/feudalnav_tick_log.yaml")
PLAIN = os.path.join(ROOT, "graphs/feudalnav.yaml")
NEAR_MISSES = os.path.join(ROOT, "tools/analysis/near_misses.py")
EPISODES = 2


def read_results(path):
    return {r["episode"]: r for r in map(json.loads, open(path))}


class TickLog(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.eps = one_house_episodes(cls.tmp.name)
        cls.run_dir = os.path.join(cls.tmp.name, "run")  # laid out as near_misses.py reads it: DIR/ticks
        cls.ticks = os.path.join(cls.run_dir, "ticks")

        def run(graph, out, *extra):
            # the graphs name their models relative to the checkout
            subprocess.run([F, "run", graph, "--episodes", str(EPISODES), "--seed", "1", "--threads", "1",
                            "--pipelines", "1", "--digest", "--quiet", "--out", out, "--set", "sim.episodes=" + cls.eps,
                            "--set", "sim.max_actions=60", *extra], check=True, capture_output=True, cwd=ROOT)
            return read_results(out)

        cls.logged = run(WITH_LOG, os.path.join(cls.run_dir, "results.jsonl"), "--set", "tick_log.dir=" + cls.ticks)
        cls.plain = run(PLAIN, os.path.join(cls.tmp.name, "plain.jsonl"))
        cls.rows = {}
        for e in cls.logged:
            with open(os.path.join(cls.ticks, f"episode-{e}.csv")) as f:
                cls.rows[e] = list(csv.DictReader(f))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_one_row_a_tick(self):
        self.assertEqual(sorted(self.logged), list(range(EPISODES)))
        self.assertEqual(sorted(os.listdir(self.ticks)), [f"episode-{e}.csv" for e in range(EPISODES)])  # no .part
        for e, r in self.logged.items():
            rows = self.rows[e]
            self.assertEqual([int(x["tick"]) for x in rows], list(range(r["ticks"])))
            self.assertEqual({int(x["episode"]) for x in rows}, {e})  # the episode index of results.jsonl
            self.assertEqual([x["finished"] for x in rows], ["0"] * (r["ticks"] - 1) + ["1"])
        self.assertEqual({r["end_reason"] for r in self.logged.values()}, {"stop", "max_actions"})

    def test_distances_are_the_judges(self):
        for e, r in self.logged.items():
            euclidean = [float(x["euclidean"]) for x in self.rows[e]]
            self.assertAlmostEqual(euclidean[-1], r["numbers"]["distance_to_goal"], delta=6e-5)  # 4 decimals
            self.assertAlmostEqual(min(euclidean), r["numbers"]["closest_to_goal"], delta=6e-5)
            self.assertEqual(int(self.rows[e][-1]["actions"]), r["numbers"]["actions"])

    def test_the_sink_changes_nothing(self):
        strip = lambda r: {k: v for k, v in r.items() if k != "wall_seconds"}
        self.assertEqual(sorted(self.plain), sorted(self.logged))
        for e in self.plain:
            self.assertTrue(self.plain[e]["digests"])
            self.assertEqual(strip(self.logged[e]), strip(self.plain[e]), f"episode {e}")

    def near_misses(self, *args):
        return subprocess.run([sys.executable, NEAR_MISSES, *args], capture_output=True, text=True, cwd=ROOT)

    def test_near_misses_reads_the_run(self):
        r = self.near_misses(self.run_dir, "--episodes", self.eps)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"# Near misses: {EPISODES} episodes", r.stdout)
        self.assertIn("episodes 2, successes 1, failures 1", r.stdout)

    def test_near_misses_refuses_with_a_reason(self):
        r = self.near_misses(os.path.join(self.tmp.name, "nowhere"), "--episodes", self.eps)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no such directory", r.stderr)
        bare = os.path.join(self.tmp.name, "bare")  # results without tick logs
        os.makedirs(bare)
        with open(os.path.join(bare, "results.jsonl"), "w") as f:
            f.write(open(os.path.join(self.tmp.name, "plain.jsonl")).read())
        r = self.near_misses(bare, "--episodes", self.eps)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no tick logs", r.stderr)
        r = self.near_misses(self.run_dir)  # a run's output names no episode set
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--episodes", r.stderr)


if __name__ == "__main__":
    unittest.main()
