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
Usage: bench/results_so_far.py OUT/results.jsonl... [--paper]"""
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

files = [a for a in sys.argv[1:] if not a.startswith("--")]
if not files: sys.exit(__doc__)
cells = defaultdict(list)
order = []
seen = set()
for line in (l for f in files for l in open(f)):
    try: r = json.loads(line)
    except ValueError: continue  # a torn last line
    if r.get("status") != "ok": continue
    g = r["graph"]
    key = (g, r.get("episode", r.get("index")))
    if key[1] is not None:
        if key in seen: continue
        seen.add(key)
    if g not in order: order.append(g)
    cat = r.get("category") or r.get("texts", {}).get("category")
    cells[(g, cat)].append((r["numbers"]["success"], r["numbers"]["spl"]))
def summary(v):
    """(success %, Wilson low %, high %, SPL %, n) of (success, spl) pairs."""
    n = len(v); k = sum(s for s, _ in v); lo, hi = wilson(k, n)
    return 100 * k / n, 100 * lo, 100 * hi, 100 * sum(p for _, p in v) / n, n

if "--paper" in sys.argv[1:]:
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
