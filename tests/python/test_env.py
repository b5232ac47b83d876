"""feudalnav.ImageGoalEnv and VectorEnv: a Python loop taking the shortest-path oracle's actions
reaches every goal, with the same metrics, action for action, as the C++ oracle graph scored by the
same judge; the Gymnasium shapes; bad actions and misuse are refused. Run by ctest with
PYTHONPATH=build/python, FEUDALNAV=the binary, FEUDALNAV_ROOT=the checkout."""
import os
import tempfile
import unittest

import numpy as np

import feudalnav

from house_episodes import one_house_episodes

F = os.environ["FEUDALNAV"]
ROOT = os.environ["FEUDALNAV_ROOT"]
ORACLE = os.path.join(ROOT, "graphs/baselines/oracle.yaml")
METRICS = ("success", "spl", "distance_to_goal", "path_length", "shortest_length", "actions")


class TheEnvironment(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.eps = one_house_episodes(cls.tmp.name)
        graph = feudalnav.Graph.load(ORACLE, set={"sim.episodes": cls.eps, "sim.width": 64, "sim.height": 48})
        cls.oracle = {r["episode"]: r["numbers"] for r in graph.run(episodes=6, seed=5, threads=2)}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_oracles_actions_from_python_reach_every_goal_as_the_oracle_graph_does(self):
        with feudalnav.ImageGoalEnv(episodes=self.eps, width=64, height=48) as env:
            self.assertEqual(env.count, 6)
            for episode in range(6):
                obs, info = env.reset(seed=5, options={"episode": episode})
                self.assertEqual(obs["rgb"].shape, (48, 64, 3))
                self.assertEqual(obs["rgb"].dtype, np.uint8)
                self.assertEqual((obs["depth"].shape, obs["depth"].dtype), ((48, 64), np.float32))
                self.assertEqual(obs["goal"].shape, (48, 64, 3))
                self.assertFalse(obs["rgb"].flags.writeable)
                total, steps = 0.0, 0
                while True:
                    obs, reward, terminated, truncated, info = env.step(info["oracle_action"])
                    total, steps = total + reward, steps + 1
                    if terminated or truncated:
                        break
                self.assertTrue(terminated and not truncated)
                self.assertEqual(info["success"], 1.0)
                for k in METRICS:
                    self.assertAlmostEqual(info[k], self.oracle[episode][k], places=9, msg=k)
                self.assertEqual(steps, info["actions"])
                # The rewards add up to the geodesic distance the episode covered.
                self.assertAlmostEqual(total, info["shortest_length"] - info["distance_to_goal"], delta=0.3)

    def test_a_vector_env_steps_its_episodes_in_parallel_pipelines(self):
        vec = feudalnav.VectorEnv(2, episodes=self.eps, width=64, height=48, seed=5)
        try:
            obs, infos = vec.reset()
            self.assertEqual(obs["rgb"].shape, (2, 48, 64, 3))
            self.assertEqual([i["episode"] for i in infos], [0, 1])
            done = {}
            while len(done) < 6:
                obs, rewards, terminated, truncated, infos = vec.step([i["oracle_action"] for i in infos])
                self.assertEqual(rewards.shape, (2,))
                for term, trunc, info in zip(terminated, truncated, infos):
                    if term or trunc:
                        self.assertEqual(info["final_observation"]["rgb"].shape, (48, 64, 3))
                        done.setdefault(info["final_info"]["episode"], info["final_info"])
            self.assertEqual(sorted(done), list(range(6)))
            for episode, info in done.items():
                self.assertEqual(info["success"], 1.0)
                for k in METRICS:
                    self.assertAlmostEqual(info[k], self.oracle[episode][k], places=9, msg=k)
        finally:
            vec.close()

    def test_episodes_from_a_split_are_made_once_as_bench_makes_them(self):
        here = os.getcwd()
        os.chdir(self.tmp.name)
        try:
            with feudalnav.ImageGoalEnv(split="val", per_category=1, width=64, height=48) as env:
                self.assertEqual((env.episodes, env.count), (os.path.join("data", "episodes", "val-1"), 6))
                obs, info = env.reset()
                self.assertEqual(obs["goal"].shape, (48, 64, 3))
            self.assertTrue(os.path.exists(os.path.join("data", "episodes", "val-1", "straight_easy.json.gz")))
        finally:
            os.chdir(here)

    def test_misuse_is_refused_with_a_reason(self):
        with feudalnav.ImageGoalEnv(episodes=self.eps, width=64, height=48) as env:
            with self.assertRaisesRegex(RuntimeError, "reset"):
                env.step(1)
            env.reset()
            with self.assertRaisesRegex(ValueError, "not 0 .stop."):
                env.step(7)
            with self.assertRaisesRegex(ValueError, "not among the 6"):
                env.reset(options={"episode": 6})
            obs, info = env.reset(options={"episode": 2})  # a reset mid-episode ends it
            self.assertEqual(info["episode"], 2)
        with self.assertRaisesRegex(ValueError, "no such episode directory"):
            feudalnav.ImageGoalEnv(episodes=os.path.join(self.tmp.name, "nowhere"))


if __name__ == "__main__":
    unittest.main(verbosity=1)
