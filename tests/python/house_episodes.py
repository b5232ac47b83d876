"""Shared by the Python tests: a small NRNS episode set in one generated test house."""
import os
import subprocess


def one_house_episodes(directory):
    """Writes one episode per category of house gen:test/0 into DIRECTORY/eps (once) and returns that path."""
    eps = os.path.join(directory, "eps")
    if not os.path.isdir(eps):
        subprocess.run([os.environ["FEUDALNAV"], "gen-episodes", "--scene", "gen:test/0", "--per-category", "1",
                        "--out", eps], check=True, capture_output=True)
    return eps
