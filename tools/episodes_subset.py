#!/usr/bin/env python3
"""Writes the episodes of an episode directory whose run results match NUMBER=VALUE as a new
episode directory (the same six category files, each episode as it was), for running a
graph on just those episodes; for example the goals the keypoint matcher can hardly see:

  feudalnav run graphs/examples/goal_keypoints.yaml --episodes 600 \\
    --set sim.episodes=data/episodes/test-100 --out goal_keypoints.jsonl
  tools/episodes_subset.py goal_keypoints.jsonl view_cue=1 data/episodes/test-100 data/episodes/test-100-view-cue

Result i is the i-th episode the simulator plays from the directory, whose six category files it
interleaves (one of each category in turn), so the directory's files must have been run whole,
from episode 0. A new directory gives its episodes new indices, hence new episode seeds: compare
graphs on the subset with each other, not with a run of the whole directory."""
import gzip
import json
import os
import sys

CATEGORIES = [f"{p}_{d}" for p in ("straight", "curved") for d in ("easy", "medium", "hard")]


def main(argv):
    if len(argv) != 5 or "=" not in argv[2]:
        sys.exit(__doc__)
    results, condition, src, out = argv[1], argv[2], argv[3], argv[4]
    key, value = condition.split("=", 1)
    try:
        float(value)
    except ValueError:
        sys.exit(f"{condition}: the value must be a number (results' numbers)")
    files = {c: os.path.join(src, c + ".json.gz") for c in CATEGORIES}
    sets = {c: json.load(gzip.open(f))["episodes"] for c, f in files.items() if os.path.exists(f)}
    if not sets:
        sys.exit(f"{src}: no category files")
    order = []  # the simulator's order: one of each category in turn
    for i in range(max(len(v) for v in sets.values())):
        order += [(c, i) for c in CATEGORIES if c in sets and i < len(sets[c])]
    keep = {c: [] for c in sets}
    with open(results) as f:
        for n, line in enumerate(f, 1):
            r = json.loads(line)
            e = r["episode"]
            if not 0 <= e < len(order):
                sys.exit(f"{results}:{n}: episode {e} is not one of the {len(order)} in {src}")
            got = r.get("numbers", {}).get(key)
            if got is not None and float(got) == float(value):
                c, i = order[e]
                keep[c].append((i, sets[c][i]))
    os.makedirs(out, exist_ok=True)
    total = 0
    for c, kept in keep.items():
        kept.sort(key=lambda t: t[0])
        with gzip.open(os.path.join(out, c + ".json.gz"), "wt") as f:
            json.dump({"episodes": [e for _, e in kept]}, f)
        total += len(kept)
        print(f"{c}: {len(kept)} of {len(sets[c])}")
    print(f"{total} episodes in {out}")


if __name__ == "__main__":
    main(sys.argv)
