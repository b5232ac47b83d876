#!/usr/bin/python3
"""Would turning in place have found the goal? At the closest pose of each failed episode that came
within 1 m (near_misses.py's), render the 24 headings 15 degrees apart and play them into
FeudalNav's own goal matcher (graphs/analysis/turn_in_place.yaml); count the episodes where some
heading lets it locate the goal within 1 m and within 0.5 m (the worker's stop radius).

    /usr/bin/python3 tools/analysis/turn_in_place.py results/near-miss-100/shard-0-of-10 results/near-miss-100/shard-1-of-10

It takes about a minute (the views are rendered with `feudalnav render`, into a temporary
directory unless --work). It measures what the matcher can see from that spot, not what the agent
would do there.

Caveat: the poses come from the tick log, rounded to 0.1 mm and 1e-5 rad, and keypoint matches are
sensitive to that: replaying the logged poses of an episode (episode 0 of data/episodes/test-14,
120 ticks) gave the logged confidence on all 120 ticks from full-precision poses, but on 90 from
the rounded ones. So a heading's answer is that of a pose a hair away from the logged one, which
may differ from what the matcher said there; the count over 20 episodes is what to read.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import near_misses

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADINGS = 24


def scene_spec(scene_id):
    """sim::scene_spec_for: data/scene_datasets/feudalnav/test_3.glb -> gen:test/3"""
    prefix = "data/scene_datasets/feudalnav/"
    stem = scene_id[len(prefix):-4] if scene_id.startswith(prefix) and scene_id.endswith(".glb") else ""
    split, _, num = stem.rpartition("_")
    return f"gen:{split}/{num}" if split and num.isdigit() and "/" not in stem else scene_id


def call(command):
    """runs a feudalnav command quietly; its output only when it fails"""
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"turn_in_place: {' '.join(command)} failed ({r.returncode}):\n{r.stdout}{r.stderr}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    near_misses.add_input_args(p)
    p.add_argument("--feudalnav", default=os.path.join(ROOT, "build/tools/feudalnav"), help="the binary")
    p.add_argument("--work", help="keep the views, cases and replay results here (default: a temporary directory, removed)")
    args = p.parse_args()
    results, d = near_misses.load(args)
    if args.work:
        os.makedirs(args.work, exist_ok=True)
        run(args, results, d, args.work)
    else:
        with tempfile.TemporaryDirectory(prefix="turn_in_place.") as work:
            run(args, results, d, work)


def run(args, results, d, work):
    cases = []
    for e in near_misses.failed_near(results, d):
        g = d[d.episode == e]
        c = g.loc[g.euclidean.idxmin()]
        spec = results[e]["spec"]
        goal = spec["goals"][0]
        gyaw = math.degrees(2 * math.atan2(goal["rotation"][1], goal["rotation"][3]))
        prefix = os.path.join(work, f"episode-{e}")
        # one render call per case: the goal image, then the headings (`render --poses`: x,y,z yaw_deg name)
        with open(prefix + ".poses", "w") as f:
            f.write("{},{},{} {} goal\n".format(*goal["position"], gyaw))
            for k in range(HEADINGS):
                f.write(f"{c.px},{c.py},{c.pz} {math.degrees(c.yaw) + 15 * k} {k:03d}\n")
        call([args.feudalnav, "render", scene_spec(spec["scene_id"]), "--poses", prefix + ".poses", "--depth16",
              "--out", prefix])
        cases.append(dict(episode=int(e), closest=float(c.euclidean), goal=f"{prefix}_goal_rgb.png",
                          views=[[f"{prefix}_{k:03d}_rgb.png", f"{prefix}_{k:03d}_depth.png"] for k in range(HEADINGS)]))
    if not cases:
        print("no failed episode came within 1 m")
        return
    json.dump(cases, open(os.path.join(work, "cases.json"), "w"), indent=1)
    out = os.path.join(work, "results.jsonl")
    if os.path.exists(out):
        os.remove(out)
    call([args.feudalnav, "run", os.path.join(ROOT, "graphs/analysis/turn_in_place.yaml"), "--episodes",
          str(len(cases)), "--threads", "1", "--pipelines", "1", "--quiet", "--out", out,
          "--set", "views.manifest=" + os.path.join(work, "cases.json")])
    runs = {r["episode"]: r for r in map(json.loads, open(out))}
    print(f"# Turning in place at the closest pose of the {len(cases)} failed episodes that came within 1 m")
    print(f"headings (of {HEADINGS}) where the matcher saw the goal, located it, located it within 1 m and 0.5 m; its best confidence")
    print("| ep | closest m | seen | located | within 1 m | within 0.5 m | max conf |")
    print("|---|---|---|---|---|---|---|")
    within_1 = within_05 = 0
    for i, c in enumerate(cases):
        if runs[i]["status"] != "ok":
            sys.exit(f"turn_in_place: the replay of episode {c['episode']} failed: {runs[i]['error']}")
        n = runs[i]["numbers"]
        within_1 += n.get("within_1", 0) > 0
        within_05 += n.get("within_05", 0) > 0
        print(f"| {c['episode']} | {c['closest']:.2f} | {n.get('seen', 0):.0f} | {n.get('located', 0):.0f} "
              f"| {n.get('within_1', 0):.0f} | {n.get('within_05', 0):.0f} | {n.get('max_conf', 0):.2f} |")
    print(f"\nsome heading locates the goal within 1 m in {within_1} of {len(cases)} episodes, "
          f"within 0.5 m in {within_05} of {len(cases)}")


if __name__ == "__main__":
    main()
