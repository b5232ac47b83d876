#!/usr/bin/env bash
# The scripts that make docs/RESULTS.md's figures (bench/results_so_far.py,
# results_tables.py, results_chart.py) on a crafted results file whose numbers
# are known: Wilson intervals, paired differences, exact McNemar p-values, the
# targets' verdicts; a torn last line (a bench still writing) is skipped.
set -euo pipefail
ROOT=$(cd "$1" && pwd); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
B="$ROOT/bench"
python3 - "$T/r.jsonl" <<'PY'
import json, sys
cats = ["straight_easy", "straight_medium", "straight_hard", "curved_easy", "curved_medium", "curved_hard"]
with open(sys.argv[1], "w") as f:
    for e in range(60):  # FeudalNav succeeds on even episodes, the twin on every fourth
        for g, s in (("feudalnav", e % 2 == 0), ("feudal_depth_twin", e % 4 == 0)):
            f.write(json.dumps({"graph": g, "episode": e, "category": cats[e % 6], "status": "ok", "end_reason": "stop",
                                "numbers": {"success": float(s), "spl": 0.5 * s, "actions": 10.0, "path_length": 2.0}}) + "\n")
    f.write('{"graph": "feudalnav", "epis')
PY
check() {  # FILE TEXT: FILE holds the line fragment TEXT
  grep -qF -- "$2" "$1" || { echo "expected '$2' in:"; cat "$1"; exit 1; }
}
python3 "$B/results_so_far.py" "$T/r.jsonl" --paper > "$T/paper.md"
check "$T/paper.md" "| feudalnav | 66.7 [49, 81] / 33.3 | 33.3 [19, 51] / 16.7 | 60 |"   # Wilson of 20/30, 10/30
python3 "$B/results_so_far.py" "$T/r.jsonl" --paired feudalnav feudal_depth_twin > "$T/paired.md"
check "$T/paired.md" "| straight | 30 | 66.7 | 33.3 | +33.3 [+16.2, +50.5] | 10 / 0 | 0.002 |"  # 2 x 0.5^10
check "$T/paired.md" "| curved | 30 | 33.3 | 16.7 | +16.7 [+3.1, +30.2] | 5 / 0 | 0.062 |"      # 2 x 0.5^5
python3 "$B/results_tables.py" "$T/r.jsonl" > "$T/tables.md"
check "$T/tables.md" "| FeudalNav straight success >= 47.6 % | 66.7 % | **met** (+19.1) |"
check "$T/tables.md" "beats the twin (all episodes) | 50.0 vs 25.0: +25.0 [+14.0, +36.0], 15 / 0 | **met** (p < 0.001) |"
if command -v gnuplot > /dev/null; then
  python3 "$B/results_chart.py" --out "$T/chart.png" "$T/r.jsonl" > /dev/null
  [ "$(head -c 4 "$T/chart.png" | tail -c 3)" = PNG ] || { echo "results_chart wrote no PNG"; exit 1; }
fi
if python3 "$B/results_tables.py" "$T/missing.jsonl" 2> "$T/err"; then echo "a missing file was accepted"; exit 1; fi
check "$T/err" "no such file: $T/missing.jsonl"
echo "results scripts: ok"
