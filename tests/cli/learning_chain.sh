#!/usr/bin/env bash
# The learning chain from the command line on a tiny dataset: collect (train
# and held-out trajectories), cluster, train both encoders, score them and
# calibrate alpha, train a map WayNet and a plain one and the behaviour-cloning
# baseline, score WayNets with eval-waynet, write the manifest; an
# interrupted training resumes; bad input is refused by name.
set -euo pipefail
F=$1; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
small=(--width 160 --height 120 --max-actions 120)
"$F" collect --trajectories 3 --out "$T/demos" "${small[@]}" > "$T/collect.out" 2> /dev/null
grep -q "collect: 3 trajectories" "$T/collect.out" || { cat "$T/collect.out"; exit 1; }
test "$(ls -d "$T"/demos/Virtual/FeudalNav/traj_train_* | wc -l)" = 3
"$F" collect --trajectories 3 --out "$T/demos" "${small[@]}" > "$T/again" 2>&1
grep -q "3 trajectories already recorded" "$T/again"  # kept, not recorded again
"$F" collect --split val --trajectories 2 --out "$T/val" "${small[@]}" --threads 0 > "$T/val.out" 2> /dev/null
cores=$(getconf _NPROCESSORS_ONLN)  # --threads 0 is this machine's cores, in the singular for one
if [ "$cores" = 1 ]; then want="(1 thread)"; else want="($cores threads)"; fi
grep -qF "$want" "$T/val.out" || { echo "want $want:"; cat "$T/val.out"; exit 1; }
"$F" cluster "$T/demos" --report "$T/clusters.md" > /dev/null 2>&1
grep -q "all 3 houses" "$T/clusters.md"
"$F" cluster "$T/val" > /dev/null 2>&1
tiny=(--width 4 --input-width 32 --input-height 24 --batch 8 --threads 1)
"$F" train encoder --data "$T/demos" --steps 20 --features 16 --groups 8 "${tiny[@]}" --out "$T/m/enc.pt" > "$T/enc.out" 2> /dev/null
grep -q "train encoder: smog" "$T/enc.out"
"$F" train encoder --method moco --data "$T/demos" --steps 20 --features 16 "${tiny[@]}" --out "$T/m/moco.pt" > /dev/null 2>&1
"$F" eval-encoders "$T/m/enc.pt" "$T/m/moco.pt" --val "$T/val" --out "$T/eval" > "$T/eval.out" 2> /dev/null
grep -q "| untrained |" "$T/eval.out" && grep -q "chosen alpha" "$T/eval.out" && test -s "$T/eval/encoder_distances.png"
grep -q '"alpha"' "$T/m/enc.pt.json"
"$F" train waynet --variant rgbd_mpm --data "$T/demos" --val "$T/val" --encoder "$T/m/enc.pt" --steps 20 "${tiny[@]}" \
  --figure-dir "$T/fig" --out "$T/m/waynet-rgbd-mpm.pt" > "$T/wn.out" 2> /dev/null
grep -q "held out" "$T/wn.out" && test -s "$T/fig/waynet-rgbd_mpm.png"
# Interrupted at step 10 (a checkpoint exists), resumed to 20: the same weights as one run of 20.
"$F" train waynet --variant rgb --data "$T/demos" --val "" --steps 20 "${tiny[@]}" --out "$T/m/a.pt" > /dev/null 2>&1
"$F" train waynet --variant rgb --data "$T/demos" --val "" --steps 10 "${tiny[@]}" --out "$T/m/b.pt" > /dev/null 2>&1
"$F" train waynet --variant rgb --data "$T/demos" --val "" --steps 20 "${tiny[@]}" --out "$T/m/b.pt" > "$T/resume" 2>&1
grep -q "resuming from" "$T/resume"
grep -q '"resumed_from_step": 10' "$T/m/b.pt.json" && grep -q '"resumed_from_step": 0' "$T/m/a.pt.json"
# Three trainings at once on inputs no earlier one cached (train_all.sh runs two at a time): each
# builds the frame cache; all succeed, and equal seeds give equal training logs.
par=(--variant rgb --data "$T/demos" --val "" --steps 4 --width 4 --input-width 40 --input-height 30 --batch 8 --threads 1)
for k in 1 2 3; do "$F" train waynet "${par[@]}" --out "$T/m/par$k.pt" > "$T/par$k.out" 2>&1 & done
for k in 1 2 3; do wait -n || { cat "$T"/par*.out; exit 1; }; done
cmp <(grep "^step 4 " "$T/m/par1.pt.log") <(grep "^step 4 " "$T/m/par3.pt.log")
! ls "$T"/demos/Virtual/FeudalNav/*/*.tmp* 2> /dev/null  # no temporary file left behind
# eval-waynet: both WayNets on the held-out frames, each on its own inputs; the confusion's rows
# hold every frame once.
"$F" eval-waynet "$T/m/waynet-rgbd-mpm.pt" "$T/m/a.pt" --val "$T/val" --encoder "$T/m/enc.pt" --out "$T/ev.json" \
  > "$T/ev.out" 2> /dev/null
grep -q "held-out frames of 2 trajectories" "$T/ev.out" && grep -q "^| forward |" "$T/ev.out"
python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
assert [m['variant'] for m in r] == ['rgbd_mpm', 'rgb'], r
for m in r: assert sum(map(sum, m['cells'])) == m['frames'] > 0, m
" "$T/ev.json"
if "$F" eval-waynet "$T/m/enc.pt" --val "$T/val" > /dev/null 2> "$T/err"; then exit 1; fi
grep -q "enc.pt: a model of kind 'encoder', not a WayNet" "$T/err" || { cat "$T/err"; exit 1; }
grep "^step 20 " "$T/m/a.pt.log" > "$T/a20"; grep "^step 20 " "$T/m/b.pt.log" > "$T/b20"; cmp "$T/a20" "$T/b20"
# The behaviour-cloning baseline: windows of 4 observations, scored on the held-out choices.
"$F" train bc --data "$T/demos" --val "$T/val" --steps 10 --window 4 --hidden 8 --width 4 --input-width 32 --input-height 24 \
  --batch 2 --out "$T/m/bc.pt" > "$T/bc.out" 2> /dev/null
grep -q "held out .*the demonstrator's choice" "$T/bc.out" || { cat "$T/bc.out"; exit 1; }
grep -q '"kind": "bc"' "$T/m/bc.pt.json"
"$F" manifest "$T/m" > /dev/null
grep -q "waynet-rgbd-mpm.pt" "$T/m/MANIFEST.md" && grep -q "bc.pt" "$T/m/MANIFEST.md"
# Refusals name what is wrong.
if "$F" train waynet --variant rgbd_mpm --data "$T/demos" --encoder "$T/nope.pt" --alpha 1 > /dev/null 2> "$T/err"; then exit 1; fi
grep -q "nope.pt does not exist" "$T/err" || { cat "$T/err"; exit 1; }
if "$F" train encoder --data "$T/val/nothing" > /dev/null 2> "$T/err"; then exit 1; fi
grep -q "no such directory" "$T/err" || { cat "$T/err"; exit 1; }
if "$F" collect --action-noise 1.5 --out "$T/x" > /dev/null 2> "$T/err"; then exit 1; fi
grep -q "action-noise" "$T/err" || { cat "$T/err"; exit 1; }
if "$F" train frobnicate > /dev/null 2> "$T/err"; then exit 1; fi
grep -q "unknown subcommand 'frobnicate'" "$T/err"
echo "learning chain: ok"
