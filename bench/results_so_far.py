#!/usr/bin/env python3
"""Success and SPL per graph and category from a bench's results.jsonl while it
is still running (feudalnav bench writes its table only when every episode is
done). Success: mean with a Wilson 95 % interval; SPL: mean +- 1.96 standard
errors (bench's own table uses a seeded bootstrap for SPL).
Usage: bench/results_so_far.py OUT/results.jsonl"""
import json, math, sys
from collections import defaultdict

COLS = ["straight_easy", "straight_medium", "straight_hard", "curved_easy", "curved_medium", "curved_hard"]

def wilson(k, n):
    if n == 0: return (0, 0)
    z, p = 1.96, k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (c - h, c + h)

cells = defaultdict(list)
order = []
for line in open(sys.argv[1]):
    try: r = json.loads(line)
    except ValueError: continue  # a torn last line
    if r.get("status") != "ok": continue
    g = r["graph"]
    if g not in order: order.append(g)
    cat = r.get("category") or r.get("texts", {}).get("category")
    cells[(g, cat)].append((r["numbers"]["success"], r["numbers"]["spl"]))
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
