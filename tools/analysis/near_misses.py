#!/usr/bin/python3
"""Why FeudalNav passes within 1 m of the goal and does not stop: tables from the tick logs of
graphs/analysis/feudalnav_tick_log.yaml (configs/near_miss.yaml runs it).

    /usr/bin/python3 tools/analysis/near_misses.py results/near-miss-100/shard-0-of-10 results/near-miss-100/shard-1-of-10

Each argument is a bench output directory (or a `feudalnav run` one: a results.jsonl, with --ticks
and --episodes). The tick logs are found from its bench.json (the config's `set: {tick_log.dir}`),
the goal camera's heading from the episode set bench.json names. Prints:
- the failed episodes that came within 1 m of the goal, one row each, and what they share;
- the successful episodes: how far away the goal was first seen, and where they stopped;
- stopping at the first tick the confidence passes a lower threshold;
- stop triggers added to the current rule (stop when the goal camera is located within 0.5 m).
A success is a stop within 1 m (the judge's). The counterfactuals are exact: a trigger added to
the current rule leaves the trajectory as logged up to the first tick where it fires.
"""
import argparse
import gzip
import json
import math
import os
import sys

import numpy as np
import pandas as pd

CATEGORIES = ["straight_easy", "straight_medium", "straight_hard", "curved_easy", "curved_medium", "curved_hard"]
NEAR = 1.0  # the judge's success distance, metres
THRESHOLDS = [0.3, 0.4, 0.5, 0.6, 0.71]  # 0.71: the matcher's beta in graphs/feudalnav.yaml
TICK_LOG = "tick_log"  # the sink's actor name in graphs/analysis/feudalnav_tick_log.yaml


def fail(message):
    sys.exit(f"near_misses: {message}")


def read_results(path, graph):
    """the finished (status ok) episodes of one graph in a results.jsonl, latest line per episode"""
    by_graph = {}
    for line in open(path):
        r = json.loads(line)
        if r.get("status") == "ok":
            r.setdefault("category", r.get("texts", {}).get("category"))  # `feudalnav run` has it in texts only
            by_graph.setdefault(r.get("graph", ""), {})[r["episode"]] = r
    if graph is None:
        if len(by_graph) > 1:
            fail(f"{path} holds several graphs ({', '.join(sorted(by_graph))}): name one with --graph")
        graph = next(iter(by_graph), "")
    return graph, by_graph.get(graph, {})


def load_dir(d, args):
    """results, tick rows and the episode set's directory of one output directory"""
    if not os.path.isdir(d):
        fail(f"{d}: no such directory")
    if not os.path.exists(os.path.join(d, "results.jsonl")):
        fail(f"{d}: no results.jsonl (not a bench or run output directory)")
    bench = {}
    if os.path.exists(os.path.join(d, "bench.json")):
        bench = json.load(open(os.path.join(d, "bench.json")))["identity"]
    graph, results = read_results(os.path.join(d, "results.jsonl"), args.graph)
    if not results:
        fail(f"{d}: no finished episodes" + (f" of graph {graph}" if graph else ""))
    entry = next((g for g in bench.get("graphs", []) if g["name"] == graph), {})
    ticks = args.ticks or entry.get("set", {}).get(TICK_LOG + ".dir") or os.path.join(d, "ticks")
    have = os.path.isdir(ticks) and any(f.startswith("episode-") and f.endswith(".csv") for f in os.listdir(ticks))
    if not have:
        fail(f"{d}: no tick logs (episode-<id>.csv) in {ticks}: run graphs/analysis/feudalnav_tick_log.yaml "
             f"(configs/near_miss.yaml), or give their directory with --ticks")
    missing = [e for e in sorted(results) if not os.path.exists(os.path.join(ticks, f"episode-{e}.csv"))]
    if missing:
        fail(f"{d}: {len(missing)} of its {len(results)} episodes have no tick log in {ticks} (e.g. episode "
             f"{missing[0]}): were they run without the tick log?")
    episodes = args.episodes or bench.get("episodes")
    if not episodes:
        fail(f"{d}: no bench.json to name the episode set: give it with --episodes")
    rows = pd.concat([pd.read_csv(os.path.join(ticks, f"episode-{e}.csv")) for e in sorted(results)])
    return results, rows, episodes


def episode_specs(directory):
    """episode index -> (category, the episode's spec): ImageGoalSim reads the six category files
    interleaved, so index i is entry i // 6 of category i % 6 (docs/BENCH.md)"""
    files = {}
    for c in CATEGORIES:
        path = os.path.join(directory, c + ".json.gz")
        if not os.path.exists(path):
            fail(f"episode set {directory}: no {c}.json.gz (paths are taken from the working directory: "
                 f"run where bench ran, or give --episodes)")
        files[c] = json.load(gzip.open(path))["episodes"]
    return lambda i: (CATEGORIES[i % 6], files[CATEGORIES[i % 6]][i // 6])


def wrap_deg(a):
    return (np.asarray(a) + 180.0) % 360.0 - 180.0


def load(args):
    results, frames, specs = {}, [], {}
    for d in args.dirs:
        r, rows, episodes = load_dir(d, args)
        if episodes not in specs:
            specs[episodes] = episode_specs(episodes)
        for e in r:
            r[e]["category_in_set"], r[e]["spec"] = specs[episodes](int(e))
        results.update(r)
        frames.append(rows)
    d = pd.concat(frames, ignore_index=True)
    goal_yaw = {}
    for e, g in d.groupby("episode"):
        n, goal = results[e]["numbers"], results[e]["spec"]["goals"][0]
        # the logs must be of these episodes: goal, category and the judge's distances agree
        p, q = goal["position"], goal["rotation"]
        if abs(p[0] - g.gx.iloc[0]) > 1e-3 or abs(p[2] - g.gz.iloc[0]) > 1e-3 \
                or results[e]["category_in_set"] != results[e]["category"]:
            fail(f"episode {e}: its tick log's goal or category is not the episode set's (another episode set?)")
        if len(g) != results[e]["ticks"] or abs(g.euclidean.min() - n["closest_to_goal"]) > 1e-3 \
                or abs(g.euclidean.iloc[-1] - n["distance_to_goal"]) > 1e-3:
            fail(f"episode {e}: its tick log does not agree with results.jsonl (ticks, closest or final distance)")
        goal_yaw[e] = math.degrees(2 * math.atan2(q[1], q[3]))  # a rotation about +Y: [0, sin(t/2), 0, cos(t/2)]
    # the agent's heading relative to the goal camera's (0: looking the way the goal image looks)
    d["rel_yaw"] = wrap_deg(np.degrees(d.yaw) - d.episode.map(goal_yaw))
    # the goal's direction from the agent's heading (+ = to its left; forward is (-sin yaw, -cos yaw))
    d["bearing"] = wrap_deg(np.degrees(np.arctan2(-(d.gx - d.px), -(d.gz - d.pz)) - d.yaw))
    d["est"] = np.hypot(d.goal_forward, d.goal_right)  # the matcher's distance to the goal, when located
    return results, d


def consecutive(mask, k):
    """mask held on the k ticks ending at each tick"""
    return mask.astype(int).groupby((~mask).cumsum()).cumsum() >= k


def remembered(g, radius):
    """stop within `radius` of the last point the matcher located the goal at, put in the world
    with the agent's true pose (perfect odometry: an upper bound for dead reckoning)"""
    s, c = np.sin(g.yaw), np.cos(g.yaw)
    loc = (g.located == 1).values
    mx = pd.Series(np.where(loc, g.px - g.goal_forward * s + g.goal_right * c, np.nan)).ffill().values
    mz = pd.Series(np.where(loc, g.pz - g.goal_forward * c - g.goal_right * s, np.nan)).ffill().values
    return np.hypot(g.px.values - mx, g.pz.values - mz) <= radius  # NaN (nothing located yet): False


def first(g, mask):
    return g[np.asarray(mask)].iloc[0] if np.asarray(mask).any() else None


def add_input_args(p):
    """the options that say what to read (turn_in_place.py takes them too)"""
    p.epilog = "Run from the directory bench ran in (bench.json's paths are relative to it)."
    p.add_argument("dirs", nargs="+", metavar="DIR", help="bench output directory (one per shard)")
    p.add_argument("--graph", help="the graph to read, when results.jsonl holds several")
    p.add_argument("--ticks", metavar="DIR", help="directory of the tick logs (default: bench.json's tick_log.dir, else DIR/ticks)")
    p.add_argument("--episodes", metavar="DIR", help="the episode set (default: bench.json's)")


def failed_near(results, d):
    """the failed episodes that came within NEAR of the goal"""
    return [e for e, g in d.groupby("episode") if results[e]["numbers"]["success"] != 1 and g.euclidean.min() <= NEAR]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_input_args(p)
    args = p.parse_args()
    results, d = load(args)
    G = dict(tuple(d.groupby("episode")))
    eps = sorted(G)
    ok = {e: results[e]["numbers"]["success"] == 1 for e in eps}
    succ = [e for e in eps if ok[e]]
    fails = [e for e in eps if not ok[e]]
    near = failed_near(results, d)

    print(f"# Near misses: {len(eps)} episodes of {', '.join(args.dirs)}")
    reasons = pd.Series([results[e]["end_reason"] for e in fails], dtype=object).value_counts().to_dict()
    print(f"episodes {len(eps)}, successes {len(succ)}, failures {len(fails)}, failed within 1 m {len(near)}"
          f" ({100 * len(near) / max(1, len(fails)):.0f} % of failures); end reasons of failures: {reasons}")

    print("\n## Failed episodes that came within 1 m")
    print("ticks: ticks within 1 m; visits: times it came within 1 m; closest, geod: euclidean and geodesic m at the\n"
          "closest tick. Within 1 m: conf, the matcher's best confidence; seen, located: whether it saw the goal\n"
          "(conf > beta) and located it; est, its smallest located distance (m). yaw: the heading relative to the\n"
          "goal camera's at the closest tick (deg), min abs yaw: within 1 m; bearing: the goal's direction from the\n"
          "heading at the closest tick (+ left); first seen: distance @ tick; kp: the goal image's keypoints.")
    print("| ep | category | ticks | visits | closest | geod | conf | seen | located | est | yaw | min abs yaw | bearing "
          "| first seen | kp |")
    print("|" + "---|" * 15)
    R = []
    for e in near:
        g = G[e]
        inside = g.euclidean <= NEAR
        n, c = g[inside], g.loc[g.euclidean.idxmin()]
        visits = int((inside.astype(int).diff() == 1).sum() + inside.iloc[0])
        located = n[n.located == 1]
        f = first(g, g.seen == 1)
        R.append(dict(ticks=len(n), closest=c.euclidean, geod=c.geodesic, conf=n.confidence.max(),
                      seen=int(n.seen.max()), located=int(n.located.max()), yaw=c.rel_yaw,
                      min_yaw=n.rel_yaw.abs().min()))
        print(f"| {e} | {results[e]['category']} | {len(n)} | {visits} | {c.euclidean:.2f} | {c.geodesic:.2f} "
              f"| {n.confidence.max():.2f} | {R[-1]['seen']} | {R[-1]['located']} "
              f"| {'-' if located.empty else f'{located.est.min():.2f}'} | {c.rel_yaw:+.0f} | {R[-1]['min_yaw']:.0f} "
              f"| {c.bearing:+.0f} | {'-' if f is None else f'{f.euclidean:.2f} m @{int(f.tick)}'} "
              f"| {results[e]['numbers'].get('goal_keypoints', float('nan')):.0f} |")
    R = pd.DataFrame(R)
    if len(R):
        print(f"\nmedian ticks within 1 m {R.ticks.median():.0f} (min {R.ticks.min()}, max {R.ticks.max()}); "
              f"median max conf within 1 m {R.conf.median():.2f}; seen within 1 m in {R.seen.sum()}/{len(R)}, located in "
              f"{R.located.sum()}/{len(R)}; |rel yaw| at closest > 60 deg in {(R.yaw.abs() > 60).sum()}/{len(R)}, ever "
              f"within 60 deg while <=1 m in {(R.min_yaw <= 60).sum()}/{len(R)}; geodesic > euclid + 0.5 m at closest in "
              f"{(R.geod > R.closest + 0.5).sum()}/{len(R)}")
        nn = d[d.episode.isin(near) & (d.euclidean <= NEAR)]
        face = nn.rel_yaw.abs() <= 60
        print(f"within-1m ticks of failed-near episodes: {len(nn)}; facing the goal's way (|rel yaw|<=60): {face.sum()}, "
              f"their conf median {nn[face].confidence.median():.2f} max {nn[face].confidence.max():.2f}; facing away: "
              f"median {nn[~face].confidence.median():.2f} max {nn[~face].confidence.max():.2f}")

    print("\n## Successful episodes: the first tick the goal is seen (conf > beta), and the stop")
    S = []
    for e in succ:
        g = G[e]
        f = first(g, g.seen == 1)
        if f is None:  # stopped without seeing the goal: not FeudalNav's position rule
            continue
        st = g[g.stopped == 1]
        # the stop is decided on the tick before `stopped` (the action reaches the simulator a tick later)
        stop_tick = int(st.tick.iloc[0]) - 1 if len(st) else int(g.tick.max())
        S.append(dict(dist=f.euclidean, wait=stop_tick - int(f.tick), stop=g[g.tick == stop_tick].euclidean.iloc[0]))
    S = pd.DataFrame(S)
    if len(S):
        print(f"median: distance at first seen {S.dist.median():.2f} m (IQR {S.dist.quantile(.25):.2f}-"
              f"{S.dist.quantile(.75):.2f}), ticks from first seen to stop {S.wait.median():.0f}, distance at stop "
              f"{S.stop.median():.2f} m; first seen within 1 m in {(S.dist <= 1).sum()}/{len(S)}")
    else:
        print("none succeeded")

    print("\n## A lower threshold: stop at the first tick with conf > T (exact: the trajectory before it is the logged one)")
    print("| T | first within 1 m | first farther (false stop) | never | of which episodes now successful: still within 1 m "
          "/ now false | failed-near with a tick >T within 1 m | any tick >T within 1 m (all eps) |")
    print("|---|---|---|---|---|---|---|")
    for t in THRESHOLDS:
        good = bad = never = sg = sb = fn = anyn = 0
        for e in eps:
            g = G[e]
            h = first(g, g.confidence > t)
            if h is None:
                never += 1
            elif h.euclidean <= NEAR:
                good += 1
                sg += ok[e]
            else:
                bad += 1
                sb += ok[e]
            hit = bool(((g.confidence > t) & (g.euclidean <= NEAR)).any())
            anyn += hit
            fn += hit and e in near
        print(f"| {t} | {good} | {bad} | {never} | {sg} / {sb} | {fn}/{len(near)} | {anyn} |")

    print(f"\n## Stop triggers added to the current rule (located within 0.5 m); successes of {len(eps)}, now {len(succ)}")
    print("| extra trigger | successes | new | lost | stops > 1 m |")
    print("|---|---|---|---|---|")
    current = lambda g: (g.located == 1) & (g.est <= 0.5)
    triggers = {"none (the current rule alone)": lambda g: np.zeros(len(g), bool)}
    triggers.update({f"located within {r} m on 2 ticks in a row": (lambda r: lambda g: consecutive(
        (g.located == 1) & (g.est <= r), 2))(r) for r in (0.6, 0.7, 0.8, 1.0)})
    triggers["within 0.75 m of the last located point (upper bound: uses the true pose)"] = lambda g: remembered(g, 0.75)
    for name, trigger in triggers.items():
        n_ok = new = lost = false = 0
        for e in eps:
            g = G[e]
            hit = first(g, current(g).values | np.asarray(trigger(g)))
            s = hit is not None and hit.euclidean <= NEAR
            false += hit is not None and not s
            n_ok += s
            new += s and not ok[e]
            lost += ok[e] and not s
        print(f"| {name} | {n_ok} | {new} | {lost} | {false} |")


if __name__ == "__main__":
    main()
