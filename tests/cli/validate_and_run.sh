#!/usr/bin/env bash
# validate / graph / run from the command line: good graphs pass, a bad one is
# refused with file:line:column, results stream to a JSON-lines file.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
for g in "$ROOT"/graphs/examples/*.yaml; do "$F" validate "$g" > /dev/null; done
cat > "$T/bad.yaml" <<'YAML'
actors:
  a: {type: Counter}
  b: {type: Accumulator}
connect:
  - a.count -> b.valu
YAML
if "$F" validate "$T/bad.yaml" 2> "$T/err"; then echo "bad graph accepted"; exit 1; fi
grep -q "bad.yaml:5:5: error: 'b' (Accumulator) has no input 'valu' (fix: did you mean 'value'?)" "$T/err" || { cat "$T/err"; exit 1; }
# (Outputs go to files before grep -q reads them: with pipefail, a grep that stops at its first
# match can make the writer before it die of SIGPIPE and fail the pipe.)
"$F" graph "$ROOT/graphs/examples/camera_split.yaml" > "$T/dot"
grep -q "cluster_camera" "$T/dot"
# --list groups the actor types by library, the framework's demos first; test-only actors are not shipped.
"$F" validate --list > "$T/list"
# A build with Python actors (FEUDALNAV_BUILD_PYTHON) lists their family last, by how to name one.
headers=$(grep '^# ' "$T/list" | tr '\n' '|')
case "$headers" in
  "# framework examples|# simulator|# agent|# baselines|") ;;
  "# framework examples|# simulator|# agent|# baselines|# python|")
    grep -q '^python:\.\.\.: python:module.Class names a class' "$T/list" || { tail -3 "$T/list"; exit 1; } ;;
  *) grep '^# ' "$T/list"; exit 1 ;;
esac
sed -n '/^# agent/,/^# baselines/p' "$T/list" > "$T/agent"
grep -q "^WayNet: " "$T/agent" || { echo "WayNet is not listed under agent"; exit 1; }
if grep -qE "^(Faulty|AgentProbe|NeedsModel|Oracle):" "$T/list"; then echo "a test-only actor is in the shipped binary"; exit 1; fi
if command -v dot > /dev/null; then  # --png: any file name, a missing directory named
  "$F" graph "$ROOT/graphs/examples/camera_split.yaml" --png "$T/it's a graph.png" > /dev/null 2>&1
  [ "$(head -c 4 "$T/it's a graph.png" | tail -c 3)" = PNG ] || { echo "graph --png wrote no PNG"; exit 1; }
  if "$F" graph "$ROOT/graphs/examples/camera_split.yaml" --png "$T/none/g.png" > /dev/null 2> "$T/err"; then exit 1; fi
  grep -q "no directory $T/none" "$T/err" || { cat "$T/err"; exit 1; }
fi
"$F" run "$ROOT/graphs/examples/counter_chain.yaml" --episodes 5 --out "$T/r.jsonl" --quiet 2> /dev/null
[ "$(wc -l < "$T/r.jsonl")" -eq 5 ] || { echo "expected 5 result lines"; exit 1; }
grep -c '"status":"ok"' "$T/r.jsonl" | grep -q 5
if "$F" run "$ROOT/graphs/examples/counter_chain.yaml" --threads x 2> "$T/err"; then exit 1; fi
grep -q "expects an integer" "$T/err"
# An episode that fails (here: its scene does not exist) fails the run, after the others finished.
"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null 2>&1
gzip -dc "$T/eps/curved_easy.json.gz" | sed 's/"scene_id":"[^"]*"/"scene_id":"gen:test\/no-such"/' | gzip > "$T/bad.json.gz"
mv "$T/bad.json.gz" "$T/eps/curved_easy.json.gz"
set +e
"$F" run "$ROOT/graphs/baselines/random.yaml" --episodes 6 --set sim.episodes="$T/eps" --set sim.width=160 --set sim.height=120 \
  --out "$T/failing.jsonl" --quiet 2> "$T/err"
status=$?
set -e
[ "$status" = 1 ] || { echo "run exited $status with a failed episode"; cat "$T/err"; exit 1; }
grep -q "6 episodes (1 failed)" "$T/err" && [ "$(grep -c '"status":"ok"' "$T/failing.jsonl")" = 5 ]
# topdown of that episode names the episode file and the episode whose scene does not load.
if "$F" topdown --episodes "$T/eps/curved_easy.json.gz" --out "$T/x.png" 2> "$T/err"; then exit 1; fi
grep -q "$T/eps/curved_easy.json.gz: episode 0's scene_id 'gen:test/no-such' does not load" "$T/err" || { cat "$T/err"; exit 1; }
"$F" topdown --episodes "$T/eps/straight_easy.json.gz" --out "$T/ok.png" > /dev/null && [ -s "$T/ok.png" ]
echo "cli validate/graph/run: ok"
