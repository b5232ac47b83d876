#!/usr/bin/env bash
# `feudalnav results DIR...` on a bench output directory whose numbers are known by hand: Wilson
# intervals, exact McNemar p-values and Holm's correction, forward moves as a share of actions, how
# the failures ended;
# a torn last line (a bench still writing) is skipped; directories of two benchmarks are refused.
set -euo pipefail
F=$1; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/run"
cat > "$T/run/bench.json" <<'JSON'
{"identity": {"name": "crafted", "episodes": "nowhere", "episodes_digest": "0", "per_category": 10, "seed": 1,
  "bootstrap": {"resamples": 2000, "seed": 1},
  "graphs": [{"name": "feudalnav", "file": "graphs/feudalnav.yaml", "hash": "0", "set": {}},
             {"name": "feudal_depth_twin", "file": "graphs/baselines/feudal_depth_twin.yaml", "hash": "0", "set": {}}],
  "files": {}},
 "shard": {"index": 0, "count": 1}}
JSON
python3 - "$T/run/results.jsonl" <<'PY'
import json, sys
cats = ["straight_easy", "straight_medium", "straight_hard", "curved_easy", "curved_medium", "curved_hard"]
with open(sys.argv[1], "w") as f:
    for e in range(60):  # FeudalNav succeeds on even episodes, the twin on every fourth; 2 m walked in 10 actions
        for g, s in (("feudalnav", e % 2 == 0), ("feudal_depth_twin", e % 4 == 0)):
            numbers = {"success": float(s), "spl": 0.5 * s, "actions": 10.0, "path_length": 2.0}
            end = "stop"
            if g == "feudalnav":  # its failures: a third never stop (e % 6 == 1), a third came within 0.8 m (e % 3 == 0)
                numbers["closest_to_goal"] = 0.8 if e % 3 == 0 else 2.5
                if e % 12 == 3:  # half of those were judged with a success distance of 0.5 m, so 0.8 m was not near
                    numbers["success_distance"] = 0.5
                end = "max_actions" if e % 6 == 1 else "stop"
            f.write(json.dumps({"graph": g, "episode": e, "category": cats[e % 6], "seed": e, "status": "ok", "error": "",
                                "end_reason": end, "ticks": 11, "wall_seconds": 0.1, "texts": {"category": cats[e % 6]},
                                "numbers": numbers}) + "\n")
    f.write('{"graph": "feudalnav", "epis')
PY
check() {  # FILE TEXT: FILE holds the line fragment TEXT
  grep -qF -- "$2" "$1" || { echo "expected '$2' in:"; cat "$1"; exit 1; }
}
"$F" results "$T/run" --compare feudalnav,feudal_depth_twin > "$T/out.txt" 2> "$T/err.txt"
check "$T/out.txt" "120 of 120 graph episodes finished"
check "$T/out.txt" "feudalnav             66.7 [49, 81]      33.3 [19, 51]      50.0 [38, 62]"  # Wilson of 20/30, 10/30, 30/60
# Straight: 10 episodes only FeudalNav solved, none only the twin: p = 2 x 0.5^10; curved 2 x 0.5^5; Holm over 3.
check "$T/out.txt" "| feudalnav vs feudal_depth_twin, straight | 30 | +33.3 | 10 / 0 | 0.00195 | 0.00391 | feudalnav better |"
check "$T/out.txt" "| feudalnav vs feudal_depth_twin, curved | 30 | +16.7 | 5 / 0 | 0.0625 | 0.0625 | no difference shown |"
check "$T/out.txt" "| feudalnav | 80.0 | 80.0 |"  # 2 m / 0.25 m a step / 10 actions
# How the failures ended, near against each record's own success distance (1 m where a record has none);
# the twin's records have no closest approach (results from before the judge had it).
check "$T/out.txt" "| feudalnav | 30 | 10 (33.3 %) | 20 (66.7 %) | 5 (16.7 %) within 0.5 m or 1 m |"
check "$T/out.txt" "| feudal_depth_twin | 45 | 0 (0.0 %) | 45 (100.0 %) | not recorded |"
check "$T/err.txt" "no bootstrap over houses"
# --out writes the table files of what is finished.
"$F" results "$T/run" --out "$T/table" > /dev/null 2>&1
check "$T/table/table.md" "| feudalnav |"
# Not a bench directory: a usage error; two benchmarks: refused, naming what differs.
set +e
"$F" results "$T" > /dev/null 2> "$T/err"; rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "a directory without bench.json gave exit $rc, not 2"; exit 1; }
check "$T/err" "$T is not a bench output directory"
mkdir -p "$T/other" && sed 's/"seed": 1,/"seed": 2,/' "$T/run/bench.json" > "$T/other/bench.json" && : > "$T/other/results.jsonl"
if "$F" results "$T/run" "$T/other" > /dev/null 2> "$T/err"; then echo "read two benchmarks as one"; exit 1; fi
check "$T/err" "is another benchmark than $T/run (differs in: seed)"
# A probe benchmark on the same episodes and seed (other graphs) pairs with the table, episode by episode.
mkdir -p "$T/probe"
sed -e 's/"crafted"/"probe"/' -e 's/"feudalnav", "file": "graphs\/feudalnav.yaml"/"glimpse", "file": "graphs\/ablations\/glimpse.yaml"/' \
    -e '/feudal_depth_twin/d' -e 's/"set": {}},$/"set": {}}],/' "$T/run/bench.json" > "$T/probe/bench.json"
grep '"feudalnav", "episode"' "$T/run/results.jsonl" | sed 's/"graph": "feudalnav"/"graph": "glimpse"/; s/"success": 0.0, "spl": 0.0/"success": 1.0, "spl": 0.5/' > "$T/probe/results.jsonl"
"$F" results "$T/run" "$T/probe" --compare glimpse,feudalnav > "$T/joined.txt" 2> /dev/null || { cat "$T/probe/bench.json"; exit 1; }
check "$T/joined.txt" "results: crafted + probe, 2 directories: 180 of 180 graph episodes finished"
check "$T/joined.txt" "| glimpse vs feudalnav, all | 60 | +50.0 | 30 / 0 |"
# Two graphs as the seeds of one recipe: the mean over them, its spread, and the group in --compare.
# FeudalNav solves 30 of 60, the probe 60 of 60: mean 75, SD 35.4; against the twin's 15 of 60: +50.
"$F" results "$T/run" "$T/probe" --seed-group both=feudalnav,glimpse --compare both,feudal_depth_twin --out "$T/seeds" > "$T/seeds.txt" 2> /dev/null
check "$T/seeds.txt" "  both (2 seeds), all: 75.0 ["
check "$T/seeds.txt" "], SD 35.4 across seeds (50.0, 100.0)"
check "$T/seeds.txt" "  both vs feudal_depth_twin, all: +50.0 ["
check "$T/seeds/table.md" "## Training seeds"
check "$T/seeds/table.md" "| both | all | 60 | 75.0 ["
# A bench.json whose config had the group reports it without the option; the option cannot redefine it.
cp -r "$T/probe" "$T/probe2"
/usr/bin/env python3 - "$T/probe2/bench.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); j.setdefault("report", {})["seed_groups"] = [{"name": "both", "graphs": ["feudalnav", "glimpse"]}]
json.dump(j, open(sys.argv[1], "w"))
PY
"$F" results "$T/run" "$T/probe2" > "$T/seeds2.txt" 2> /dev/null
check "$T/seeds2.txt" "  both (2 seeds), all: 75.0 ["
if "$F" results "$T/run" "$T/probe2" --seed-group both=feudalnav,glimpse > /dev/null 2> "$T/err"; then echo "a seed group was defined twice"; exit 1; fi
check "$T/err" "--seed-group both: the benchmark already has a seed group of that name"
if "$F" results "$T/run" --seed-group both=feudalnav > /dev/null 2> "$T/err"; then echo "a group of one was accepted"; exit 1; fi
check "$T/err" "a seed group needs at least two graphs"
sed -i 's/"hash": "0"/"hash": "1"/; s/"glimpse"/"feudalnav"/; s/ablations\/glimpse/feudalnav/' "$T/probe/bench.json"
if "$F" results "$T/run" "$T/probe" > /dev/null 2> "$T/err"; then echo "one name for two graphs was accepted"; exit 1; fi
check "$T/err" "graph 'feudalnav' is another graph than in $T/run"
echo "cli results: ok"
