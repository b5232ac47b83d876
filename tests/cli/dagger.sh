#!/usr/bin/env bash
# DAgger from the command line on tiny houses: collect --dagger rolls a WayNet
# out on train houses while the demonstrator labels every frame; beta 1 is
# the plain demonstration, beta 0 lets the learner drive every frame; a seed
# fixes a round whatever the thread count; train waynet trains on the union
# and records each round's model and beta; val and test houses are refused.
set -euo pipefail
F=$1; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
small=(--width 160 --height 120 --max-actions 60 --trajectories 2 --seed 3)
tiny=(--width 4 --input-width 32 --input-height 24)
"$F" init-model --kind encoder --variant rgb --outputs 16 "${tiny[@]}" --out "$T/enc.pt" > /dev/null
"$F" init-model --kind waynet --variant rgbd_mpm3 "${tiny[@]}" --seed 2 --out "$T/learner.pt" > /dev/null
dagger=(--dagger "$T/learner.pt" --encoder "$T/enc.pt" --alpha 0.5)
graph() { find "$1" -name worker_graph.json | sort | xargs cat; }
clicks() { graph "$1" | python3 -c 'import json,sys
for t in sys.stdin.read().replace("}{", "}\n{").splitlines():
    j = json.loads(t); print([j[k]["click_point"] for k in sorted(j) if k.startswith("node")][:8])'; }

"$F" collect "${small[@]}" --threads 1 --out "$T/plain" > /dev/null 2>&1
"$F" collect "${small[@]}" --threads 1 "${dagger[@]}" --beta 1 --out "$T/beta1" > "$T/beta1.out" 2>&1
[ "$(graph "$T/plain")" = "$(graph "$T/beta1")" ] || fail "beta 1 (the expert always drives) differs from a plain collect"
grep -q "DAgger, 0 of [0-9]* frames driven by" "$T/beta1.out" || fail "beta 1: $(cat "$T/beta1.out")"

"$F" collect "${small[@]}" --threads 1 "${dagger[@]}" --beta 0 --out "$T/beta0" > "$T/beta0.out" 2>&1
frames=$(sed -n 's/.*DAgger, \([0-9]*\) of \([0-9]*\) frames.*/\1 \2/p' "$T/beta0.out")
[ -n "$frames" ] && [ "${frames% *}" = "${frames#* }" ] || fail "beta 0: not every frame was the learner's: $(cat "$T/beta0.out")"
[ "$(graph "$T/plain")" != "$(graph "$T/beta0")" ] || fail "the learner drove every frame, yet the trajectory is the demonstrator's"
# Every frame is labelled by the demonstrator: its first click (the same start) is the plain run's.
[ "$(clicks "$T/plain" | cut -c1-30)" = "$(clicks "$T/beta0" | cut -c1-30)" ] || fail "the first frames' labels are not the demonstrator's"
grep -q '"beta": 0.0' "$T/beta0/dagger.json" && grep -q "learner.pt" "$T/beta0/dagger.json" || fail "no round record"

# A learner stuck in place (this one walks into walls) hands over to the demonstrator after 2 such
# frames, until the agent walks again: it then walks farther, and the round records the takeovers.
"$F" collect "${small[@]}" --threads 1 "${dagger[@]}" --beta 0 --takeover 2 --out "$T/takeover" > "$T/takeover.out" 2>&1
grep -q "DAgger, [0-9]* of [0-9]* frames driven by .*, [1-9][0-9]* takeovers" "$T/takeover.out" || fail "no takeover: $(cat "$T/takeover.out")"
metres() { sed -n 's/.* rooms, \([0-9.]*\) m,.*/\1/p' "$1/collect.log" | awk '{s += $1} END {print s}'; }
awk -v a="$(metres "$T/takeover")" -v b="$(metres "$T/beta0")" 'BEGIN {exit !(a > b)}' ||
  fail "with takeovers the agent walked $(metres "$T/takeover") m, without $(metres "$T/beta0") m"
grep -q '"takeover": 2' "$T/takeover/dagger.json" || fail "the round's record lacks the takeover setting"

# A seed fixes a round, with 1 thread or 2.
"$F" collect "${small[@]}" --threads 2 "${dagger[@]}" --beta 0.5 --out "$T/half2" > "$T/half.out" 2>&1
"$F" collect "${small[@]}" --threads 1 "${dagger[@]}" --beta 0.5 --out "$T/half1" > /dev/null 2>&1
[ "$(graph "$T/half1")" = "$(graph "$T/half2")" ] || fail "a DAgger round differs between 1 and 2 threads"
grep -q "DAgger, [1-9][0-9]* of" "$T/half.out" || fail "beta 0.5: the learner drove no frame"

# Training on the union records the rounds.
"$F" train waynet --variant rgbd_mpm --data "$T/plain" --data "$T/half1" --val "" --encoder "$T/enc.pt" --alpha 0.5 \
  --steps 4 --batch 4 --threads 1 "${tiny[@]}" --out "$T/r1.pt" > /dev/null 2>&1 || fail "training on the union failed"
python3 - "$T" <<'PY' || fail "the model's record does not name the rounds"
import json, sys
r = json.load(open(sys.argv[1] + "/r1.pt.json"))
assert r["data"] == sys.argv[1] + "/plain + " + sys.argv[1] + "/half1", r["data"]
assert [d["beta"] for d in r["dagger"]] == [0.5], r["dagger"]
PY

set +e
"$F" collect "${small[@]}" --split val "${dagger[@]}" --out "$T/val" > "$T/val.out" 2>&1; rc=$?
set -e
[ "$rc" = 2 ] && grep -q "train houses only" "$T/val.out" || fail "DAgger on val houses was not refused ($rc)"
echo "dagger: beta 1 = the demonstration, beta 0 = the learner drives with the demonstrator's labels, fixed by its seed, rounds recorded"
