"""Steps per second of feudalnav.ImageGoalEnv from Python beside `feudalnav run` on the same agent
(the shortest-path oracle) and episodes. Prints the figures for docs/BENCHMARKS.md.
    PYTHONPATH=build/python python3 benchmarks/python_env.py [EPISODES_DIR] [N]
(default data/episodes/test-5-of-100, its first 6 episodes; 640 x 480; seed 1)."""
import json
import os
import subprocess
import sys
import tempfile
import time

import feudalnav

episodes = sys.argv[1] if len(sys.argv) > 1 else "data/episodes/test-5-of-100"
n = int(sys.argv[2]) if len(sys.argv) > 2 else 6
command = os.environ.get("FEUDALNAV", "build/tools/feudalnav")


def run_command(threads):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.jsonl")
        start = time.perf_counter()
        subprocess.run([command, "run", "graphs/baselines/oracle.yaml", "--episodes", str(n), "--seed", "1",
                        "--threads", str(threads), "--set", f"sim.episodes={episodes}", "--out", out, "--quiet"],
                       check=True, capture_output=True)
        seconds = time.perf_counter() - start
        with open(out) as f:
            steps = sum(json.loads(line)["numbers"]["actions"] for line in f)
    return steps, seconds


def run_env():
    start, steps = time.perf_counter(), 0
    with feudalnav.ImageGoalEnv(episodes=episodes, seed=1) as env:
        for episode in range(n):
            obs, info = env.reset(options={"episode": episode})
            while True:
                obs, reward, terminated, truncated, info = env.step(info["oracle_action"])
                steps += 1
                if terminated or truncated:
                    break
    return steps, time.perf_counter() - start


def run_vector(k):
    vec = feudalnav.VectorEnv(k, episodes=episodes, seed=1)
    start, steps, finished = time.perf_counter(), 0, 0
    obs, infos = vec.reset()
    while finished < n:
        obs, rewards, terminated, truncated, infos = vec.step([i["oracle_action"] for i in infos])
        steps += k
        finished += int(terminated.sum() + truncated.sum())
    seconds = time.perf_counter() - start
    vec.close()
    return steps, seconds


for name, (steps, seconds) in [("feudalnav run, 1 thread", run_command(1)), ("ImageGoalEnv, 1 env", run_env()),
                               ("feudalnav run, 2 threads", run_command(2)), ("VectorEnv(2)", run_vector(2))]:
    print(f"{name:26s} {steps:6d} steps in {seconds:6.2f} s: {steps / seconds:7.1f} steps/s")
