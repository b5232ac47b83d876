#!/usr/bin/env bash
# The agent from the command line: every graph validates; an agent wired to
# ground truth is refused naming the actor and channel; a FeudalNav graph runs
# on untrained model files from `init-model`; a missing model file fails its
# episodes by name; `calibrate-matcher` writes its curve and sets beta in a graph.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
for g in "$ROOT"/graphs/*.yaml "$ROOT"/graphs/*/*.yaml; do "$F" validate "$g" > /dev/null; done
cat > "$T/cheat.yaml" <<'YAML'
name: cheat
actors:
  sim:     {type: ImageGoalSim}
  matcher: {type: GoalMatcher}
  peek:    {type: ShortestPathOracle, agent: true}
connect:
  - sim.rgb -> matcher.rgb
  - sim.depth -> matcher.depth
  - sim.goal -> matcher.goal
  - sim.ground_truth -> peek.ground_truth
  - {from: peek.action, to: sim.action, delay: 1}
YAML
if "$F" validate "$T/cheat.yaml" 2> "$T/err"; then echo "a graph whose agent reads ground truth was accepted"; exit 1; fi
grep -q "cheat.yaml:10:5: error: agent actor 'peek' reads privileged channel sim.ground_truth" "$T/err" || { cat "$T/err"; exit 1; }

"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null
"$F" init-model --kind encoder --variant rgb --width 8 --input-width 64 --input-height 48 --outputs 16 --out "$T/enc.pt" > /dev/null
"$F" init-model --variant rgbd_mpm --width 8 --input-width 64 --input-height 48 --out "$T/waynet.pt" > /dev/null
common=(--set sim.episodes="$T/eps" --set sim.width=160 --set sim.height=120 --set sim.max_actions=30
        --set hlm.encoder="$T/enc.pt" --set hlm.map_width=64 --set hlm.map_height=48 --quiet)
"$F" run "$ROOT/graphs/feudalnav.yaml" --episodes 2 --out "$T/r.jsonl" "${common[@]}" --set mlm.model="$T/waynet.pt" 2> /dev/null
[ "$(grep -c '"status":"ok"' "$T/r.jsonl")" -eq 2 ] || { cat "$T/r.jsonl"; exit 1; }
grep -q '"success"' "$T/r.jsonl"
if "$F" run "$ROOT/graphs/feudalnav.yaml" --episodes 1 --out "$T/bad.jsonl" "${common[@]}" \
     --set mlm.model="$T/missing.pt" 2> "$T/err"; then echo "a missing model file was accepted"; exit 1; fi
grep -q "model file $T/missing.pt does not exist" "$T/err" "$T/bad.jsonl" || { cat "$T/err"; exit 1; }

# Calibration writes beta in the one place it is written: feudalnav.yaml, which the twin extends.
mkdir -p "$T/g/baselines"
cp "$ROOT/graphs/feudalnav.yaml" "$T/g/"
cp "$ROOT/graphs/baselines/feudal_depth_twin.yaml" "$T/g/baselines/twin.yaml"
lines=$(wc -l < "$T/g/feudalnav.yaml")
if "$F" calibrate-matcher --houses 1 --per-category 1 --width 160 --height 120 --out "$T/cal" \
     --write-graphs "$T/g/baselines/twin.yaml" > "$T/cal.txt" 2> "$T/cal.err"; then
  echo "calibrate-matcher wrote beta into a graph that takes it from the graph it extends"; exit 1
fi
grep -q "takes its GoalMatcher's beta from the graph it extends (../feudalnav.yaml)" "$T/cal.err" || { cat "$T/cal.err"; exit 1; }
"$F" calibrate-matcher --houses 1 --per-category 1 --width 160 --height 120 --out "$T/cal" \
  --write-graphs "$T/g/feudalnav.yaml" > "$T/cal.txt" 2> /dev/null
beta=$(grep -o '"beta":[0-9.]*' "$T/cal/calibration.json" | cut -d: -f2)
[ -s "$T/cal/pr_curve.png" ] || { echo "no precision/recall chart"; exit 1; }
grep -q "type: GoalMatcher, params: {detector: orb, beta: $(printf '%.2f' "$beta"), locate: true}" "$T/g/feudalnav.yaml" || { cat "$T/g/feudalnav.yaml"; exit 1; }
[ "$(wc -l < "$T/g/feudalnav.yaml")" -eq "$lines" ] && grep -q "^# alpha 0.25 is calibrated" "$T/g/feudalnav.yaml" || { echo "the graph's other lines changed"; exit 1; }
"$F" validate "$T/g/baselines/twin.yaml" > /dev/null
echo "cli agent graphs: ok"
