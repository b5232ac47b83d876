#!/usr/bin/env bash
# The DAgger rounds' figure for docs/LEARNING.md.
#   tools/dagger_figure.sh labels DATASET OUT.json   what a round's data teaches: the share of frames
#                                                    by the demonstrator's reason for its click, and the
#                                                    share of forward moves among the executed actions
#   tools/dagger_figure.sh figure ROUNDS.tsv OUT.png held-out in-cell share, probe success and the share
#                                                    of "turn on the spot" labels, against the round
# ROUNDS.tsv: one line per round, tab-separated: round number, label, eval-waynet JSON (its first
# model), probe table.csv (TABLE#GRAPH picks a graph's row), labels JSON (paths relative to the
# repository root). Rows 1-4 are the rounds (solid), rows 5 on a variant of them (dashed, open marks).
# TITLE sets the figure's title (default: FeudalNav's WayNet's rounds).
set -euo pipefail
case "${1:-}" in
labels)
  python3 - "$2" "$3" <<'PY'
import collections, glob, json, sys
reasons, frames, actions, forward = collections.Counter(), 0, 0, 0
for f in sorted(glob.glob(sys.argv[1] + "/Virtual/*/traj_*/worker_graph.json")):
    d = json.load(open(f))
    for k, node in d.items():
        if k.startswith("node"):
            r = node.get("reason", "")
            reasons["turn away from the obstacle" if r.startswith("turn away") else r.split(" ")[0]] += 1
            frames += 1
    actions += len(d.get("actions", []))
    forward += sum(a == "move_forward" for a in d.get("actions", []))
if frames == 0: sys.exit(sys.argv[1] + ": no trajectory (Virtual/*/traj_*/worker_graph.json)")
out = {"dataset": sys.argv[1], "frames": frames, "actions": actions, "forward_share": forward / max(actions, 1),
       "reason_share": {k: v / frames for k, v in reasons.most_common()}}
json.dump(out, open(sys.argv[2], "w"), indent=1)
print(f"{sys.argv[1]}: {frames} frames, turn labels {out['reason_share'].get('turn', 0):.1%}, forward {out['forward_share']:.1%}")
PY
  ;;
figure)
  tsv=$(mktemp); trap 'rm -f "$tsv"' EXIT
  python3 - "$2" > "$tsv" <<'PY'
import csv, json, sys
for line in open(sys.argv[1]):
    if not line.strip() or line.startswith("#"): continue
    n, label, ev, probe, labels = line.rstrip("\n").split("\t")
    e = json.load(open(ev)); e = e[0] if isinstance(e, list) else e
    probe, _, graph = probe.partition("#")  # TABLE#GRAPH: that graph's row of a table of several
    succ = [r for r in csv.DictReader(open(probe)) if r["column"] == "all" and graph in ("", r["graph"])][0]["success"]
    turn = json.load(open(labels))["reason_share"].get("turn", 0)
    print(n, f'"{label}"', 100 * e["same_cell"], succ, 100 * turn, sep="\t")
PY
  cat "$tsv"
  title=${TITLE:-"DAgger rounds for FeudalNav's WayNet (RGB-D + MPM; each round trained from scratch on the union)"}
  gnuplot <<GP
set terminal pngcairo size 820,560 font "sans,11"
set output "$3"
set title "$title"
set xlabel "round (0: the demonstrations alone)"
set ylabel "%"
set yrange [0:100]
set xtics 1
set key outside bottom center maxrows 3 width -2
set grid ytics
plot "$tsv" every ::0::3 using 1:3 with linespoints lw 2 pt 7 title "held-out clicks in cell", \
     "" every ::0::3 using 1:4 with linespoints lw 2 pt 5 title "probe success (60 val episodes)", \
     "" every ::0::3 using 1:5 with linespoints lw 2 pt 9 title "round's data: turn labels", \
     "" every ::4 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 1.5 lc 1 title "with --takeover 4: in cell", \
     "" every ::4 using 1:4 with linespoints lw 2 dt 2 pt 4 ps 1.5 lc 2 title "... probe success", \
     "" every ::4 using 1:5 with linespoints lw 2 dt 2 pt 8 ps 1.5 lc 3 title "... turn labels"
GP
  ;;
*) sed -n '2,11p' "$0"; exit 2 ;;
esac
