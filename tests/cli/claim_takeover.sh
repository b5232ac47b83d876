#!/usr/bin/env bash
# An outside participant (framework/examples/claim_copier.c, against the public
# IDL alone) copies the camera group's claim in bursts, as an attacker who
# wants to stand in for the camera would. The run must not end "ok": both
# processes fail, and the consumer names both participants: the one the claim
# is bound to and the one that repeats it. Whichever happens first (the copies
# before the agreement, or during the run), the run stops.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd)
COPIER=$(cd "$(dirname "$3")" && pwd)/$(basename "$3")
T=$(mktemp -d); trap 'kill $pc $pa 2> /dev/null || true; rm -rf "$T"' EXIT
cd "$T"
G="$ROOT/graphs/examples/camera_split.yaml"
id="takeover$$"
"$COPIER" "$id" camera 60 > copier.out 2> copier.err & pc=$!
"$F" run "$G" --group camera --run-id "$id" --episodes 2000 --peer-timeout 8 --out a.jsonl --quiet > /dev/null 2> a.err & pa=$!
set +e
"$F" run "$G" --group consumer --run-id "$id" --episodes 2000 --peer-timeout 8 --out b.jsonl --quiet > /dev/null 2> b.err
rb=$?
wait $pa; ra=$?
set -e
kill $pc 2> /dev/null || true
grep -q "copying the claim of group camera" copier.out || { echo "the copier never saw the camera's claim"; cat copier.err; exit 1; }
[ $rb -ne 0 ] || { echo "the consumer ended ok while an outsider copied the camera's claim"; cat b.err; exit 1; }
[ $ra -ne 0 ] || { echo "the camera ended ok while an outsider copied its claim"; cat a.err; exit 1; }
grep -qE "participant [0-9a-f]{32} repeats the claim of deploy group 'camera' of run '$id' that participant [0-9a-f]{32} made" b.err ||
  { echo "the consumer does not name both participants:"; cat b.err; exit 1; }
if [ -s b.jsonl ] && grep -q '"status":"ok"' b.jsonl && [ "$(grep -c '"status":"ok"' b.jsonl)" -ge 2000 ]; then
  echo "every episode was scored ok"; exit 1
fi
# The copier starting once the run is under way stops it too.
id2="takeover_late$$"
"$F" run "$G" --group camera --run-id "$id2" --episodes 100000 --peer-timeout 8 --out c.jsonl --quiet > /dev/null 2> c.err & pa=$!
"$F" run "$G" --group consumer --run-id "$id2" --episodes 100000 --peer-timeout 8 --out d.jsonl --quiet > /dev/null 2> d.err & pd=$!
for _ in $(seq 600); do [ -s d.jsonl ] && break; sleep 0.1; done
[ -s d.jsonl ] || { echo "the second run never began"; cat c.err d.err; exit 1; }
"$COPIER" "$id2" camera 60 > copier2.out 2> copier2.err & pc=$!
set +e
wait $pd; rd=$?
wait $pa; ra=$?
set -e
kill $pc 2> /dev/null || true
[ $rd -ne 0 ] && [ $ra -ne 0 ] || { echo "a run under way went on while its camera claim was copied ($ra, $rd)"; cat c.err d.err; exit 1; }
grep -qE "the run stops: participant [0-9a-f]{32} repeats the claim of deploy group 'camera'" d.err ||
  { echo "the consumer does not say why the run stopped:"; cat d.err; exit 1; }
echo "claim takeover: refused on both sides ($(grep -o 'repeats the claim' b.err | head -1))"
