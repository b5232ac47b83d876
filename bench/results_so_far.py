#!/usr/bin/env python3
"""Success and SPL per graph and category from a bench's results.jsonl while it
is still running (feudalnav bench writes its table only when every episode is
done). Success: mean with a Wilson 95 % interval; SPL: mean +- 1.96 standard
errors (bench's own table uses a seeded bootstrap for SPL).
With --paper, the paper's layout instead: straight and curved averages (the
mean of the three difficulties, as the paper's tables), each success with the
Wilson interval of its pooled episodes.
Several files (the shards of one benchmark, OUT/shard-*-of-N/results.jsonl)
are read as one; an episode that appears twice for a graph counts once.
With --paired A B, graph A against graph B on the episodes both finished
(every graph of a benchmark runs the same episodes): per kind, both success
rates pooled over the kind's episodes, their difference with a 95 % interval
of the paired difference (normal approximation: much narrower than the two
rates' own intervals, but only a guide when few episodes differ), the
discordant episodes with the exact McNemar p-value (what "A beats B" should
rest on), and the SPL difference. The latest ok line of an episode counts.
Usage: bench/results_so_far.py OUT/results.jsonl... [--paper | --paired A B]"""
import json, math, sys
from collections import defaultdict

COLS = ["straight_easy", "straight_medium", "straight_hard", "curved_easy", "curved_medium", "curved_hard"]

def wilson(k, n):
    if n == 0: return (0, 0)
    z, p = 1.96, k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))

args = sys.argv[1:]
paired = None
if "--paired" in args:
    i = args.index("--paired")
    if len(args) < i + 3: sys.exit("--paired needs two graph names\n" + __doc__)
    paired = args[i + 1:i + 3]
    del args[i:i + 3]
files = [a for a in args if not a.startswith("--")]
if not files: sys.exit(__doc__)
if paired and "--paper" in args: sys.exit("--paired and --paper are two different tables: give one")
# The latest ok line of each (graph, episode) counts, as in bench's own table.
by_episode = {}  # (graph, episode) -> (category, success, spl)
order = []
for f in files:
    for line in open(f):
        try: r = json.loads(line)
        except ValueError: continue  # a torn last line
        if r.get("status") != "ok": continue
        g = r["graph"]
        cat = r.get("category") or r.get("texts", {}).get("category") or "unknown"
        if g not in order: order.append(g)
        by_episode[(g, r.get("episode", r.get("index")))] = (cat, r["numbers"]["success"], r["numbers"]["spl"])
cells = defaultdict(list)
for (g, _), (cat, success, spl) in sorted(by_episode.items(), key=lambda kv: (kv[0][0], str(kv[0][1]))):
    cells[(g, cat)].append((success, spl))
def summary(v):
    """(success %, Wilson low %, high %, SPL %, n) of (success, spl) pairs."""
    n = len(v); k = sum(s for s, _ in v); lo, hi = wilson(k, n)
    return 100 * k / n, 100 * lo, 100 * hi, 100 * sum(p for _, p in v) / n, n

def mcnemar_p(only_a, only_b):
    """Exact two-sided McNemar p-value: the discordant episodes as a fair coin's tosses."""
    n = only_a + only_b
    if n == 0: return 1.0
    tail = sum(math.comb(n, k) for k in range(min(only_a, only_b) + 1)) / 2 ** n
    return min(1.0, 2 * tail)

def paired_difference(xs):
    """Mean and 95 % half-width (normal, n - 1 variance) of paired differences."""
    n = len(xs); m = sum(xs) / n
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / max(1, n - 1) / n)
    return m, 1.96 * se

if paired:
    a, b = paired
    for g in (a, b):
        if g not in order: sys.exit(f"no finished episodes of graph '{g}' (graphs: {', '.join(order)})")
    print(f"| kind | pairs | {a} success | {b} success | difference [95 %] | only {a} / only {b} succeeded "
          f"| McNemar p | SPL difference [95 %] |")
    print("|---|---|---|---|---|---|---|---|")
    for kind in ("straight", "curved", "all"):
        pairs = [(by_episode[(a, e)], by_episode[(b, e)]) for (g, e) in by_episode
                 if g == a and (b, e) in by_episode and (kind == "all" or by_episode[(a, e)][0].startswith(kind))]
        if not pairs: continue
        n = len(pairs)
        sa = sum(x[1] for x, _ in pairs) / n; sb = sum(y[1] for _, y in pairs) / n
        d, h = paired_difference([x[1] - y[1] for x, y in pairs])
        ds, hs = paired_difference([x[2] - y[2] for x, y in pairs])
        only_a = sum(1 for x, y in pairs if x[1] > y[1]); only_b = sum(1 for x, y in pairs if y[1] > x[1])
        print(f"| {kind} | {n} | {100*sa:.1f} | {100*sb:.1f} | {100*d:+.1f} [{100*(d-h):+.1f}, {100*(d+h):+.1f}] "
              f"| {only_a} / {only_b} | {mcnemar_p(only_a, only_b):.3f} "
              f"| {100*ds:+.1f} [{100*(ds-hs):+.1f}, {100*(ds+hs):+.1f}] |")
    sys.exit(0)

if "--paper" in args:
    print("| graph | straight avg: success [95 %] / SPL | curved avg: success [95 %] / SPL | episodes |")
    print("|---|---|---|---|")
    for g in order:
        row = []
        for kind in ("straight", "curved"):
            parts = [summary(cells[(g, c)]) for c in COLS if c.startswith(kind) and cells[(g, c)]]
            pooled = summary([x for c in COLS if c.startswith(kind) for x in cells[(g, c)]]) if parts else None
            if not parts: row.append(""); continue
            succ = sum(p[0] for p in parts) / len(parts); spl = sum(p[3] for p in parts) / len(parts)
            row.append(f"{succ:.1f} [{pooled[1]:.0f}, {pooled[2]:.0f}] / {spl:.1f}")
        total = sum(len(cells[(g, c)]) for c in COLS)
        print(f"| {g} | " + " | ".join(row) + f" | {total} |")
    sys.exit(0)

print("| graph | " + " | ".join(c.replace("_", " ") for c in COLS) + " | all |")
print("|---|" + "---|" * (len(COLS) + 1))
for g in order:
    row = []
    for c in COLS + ["all"]:
        v = [x for cc in (COLS if c == "all" else [c]) for x in cells[(g, cc)]]
        n = len(v)
        if n == 0: row.append(""); continue
        k = sum(s for s, _ in v); lo, hi = wilson(k, n)
        spl = [p for _, p in v]; m = sum(spl) / n
        se = math.sqrt(sum((p - m) ** 2 for p in spl) / max(1, n - 1) / n)
        row.append(f"{100*k/n:.1f} [{100*lo:.0f}, {100*hi:.0f}] / {100*m:.1f} ±{196*se:.1f} (n={n})")
    print(f"| {g} | " + " | ".join(row) + " |")
