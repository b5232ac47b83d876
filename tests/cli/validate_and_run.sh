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
"$F" graph "$ROOT/graphs/examples/camera_split.yaml" | grep -q "cluster_camera"
"$F" run "$ROOT/graphs/examples/counter_chain.yaml" --episodes 5 --out "$T/r.jsonl" --quiet 2> /dev/null
[ "$(wc -l < "$T/r.jsonl")" -eq 5 ] || { echo "expected 5 result lines"; exit 1; }
grep -c '"status":"ok"' "$T/r.jsonl" | grep -q 5
if "$F" run "$ROOT/graphs/examples/counter_chain.yaml" --threads x 2> "$T/err"; then exit 1; fi
grep -q "expects an integer" "$T/err"
echo "cli validate/graph/run: ok"
