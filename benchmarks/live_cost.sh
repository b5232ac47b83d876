#!/usr/bin/env bash
# What watching a run costs it: the FeudalNav graph (bundled weights, 640 x 480
# RGB-D) on generated episodes, run plain, with --record (MCAP), with
# --foxglove and no client, and with --foxglove and a client (tests/js,
# @foxglove/ws-protocol) subscribed to every image channel of both pipelines
# (raw RawImage and drawn views), interleaved ROUNDS times so that machine
# noise hits all alike. Prints steps/s of each and its ratio to plain, the
# recording's MB per 1000 steps, the frames/s the client received, and checks
# that every variant gives the same results.
#   usage: benchmarks/live_cost.sh [BUILD_DIR] [ROUNDS] [MAX_ACTIONS]
set -euo pipefail
BUILD=${1:-build}
ROUNDS=${2:-3}
MAX_ACTIONS=${3:-150}
F=$(cd "$BUILD/tools" && pwd)/feudalnav
ROOT=$(pwd)
T=$(mktemp -d)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$T"' EXIT
"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null 2>&1
run=(run graphs/feudalnav.yaml --episodes 6 --threads 2 --set sim.episodes="$T/eps" --set sim.max_actions="$MAX_ACTIONS" --digest --quiet)
strip() { sed 's/"wall_seconds":[0-9.]*//; s/"pipeline":[0-9]*//; s/"cpu_seconds[^,]*,//g' "$1" | sort; }
steps() { python3 -c "import json,sys; print(sum(json.loads(l)['ticks'] for l in open(sys.argv[1])))" "$1"; }
secs() { grep -o "episodes (0 failed) in [0-9.]* s" "$1" | grep -o "[0-9.]* s" | tr -d ' s'; }

one() {  # VARIANT ROUND: prints "steps/s" (and for record, MB/1000 steps; for a client, its frames/s)
  local v=$1 r=$2 extra=()
  case $v in
    record) extra=(--record "$T/rec.mcap") ;;
    foxglove|client) extra=(--foxglove 0) ;;
  esac
  rm -f "$T/$v.err"
  # CPU seconds of the whole process (all its threads: the run, compression, the servers, drawing).
  (cd "$ROOT" && python3 -c "
import resource, subprocess, sys
rc = subprocess.call(sys.argv[2:], stdout=subprocess.DEVNULL, stderr=open(sys.argv[1], 'w'))
u = resource.getrusage(resource.RUSAGE_CHILDREN)
open(sys.argv[1] + '.cpu', 'w').write(f'{u.ru_utime + u.ru_stime:.2f}')
sys.exit(rc)" "$T/$v.err" "$F" "${run[@]}" "${extra[@]}" --out "$T/$v.jsonl") &
  local pid=$! note=""
  if [ $v = client ]; then
    local ws=""
    for _ in $(seq 300); do ws=$(grep -so "ws://127.0.0.1:[0-9]*" "$T/$v.err" || true); [ -n "$ws" ] && break; sleep 0.05; done
    node "$ROOT/tests/js/foxglove_check.mjs" "$ws" '/image$|/views/' 600 1000000000 > "$T/client.json"
    note=$(python3 -c "
import json; d = json.load(open('$T/client.json')); n = sum(t['count'] for t in d['topics'].values())
print(f'client: {n} frames on {len(d[\"topics\"])} channels, {n / max(d[\"seconds\"], 1e-9):.1f} frames/s, {len(d[\"errors\"])} errors')")
  fi
  wait $pid
  local s; s=$(steps "$T/$v.jsonl")
  [ $v = record ] && note="$(python3 -c "import os; print(f'{os.path.getsize(\"$T/rec.mcap\") / 1e6 / $s * 1000:.0f} MB per 1000 steps')")"
  if [ $v != plain ] && ! diff -q <(strip "$T/plain.jsonl") <(strip "$T/$v.jsonl") > /dev/null; then
    echo "$v gave different results from plain"; exit 1
  fi
  echo "$v round $r: $s steps in $(secs "$T/$v.err") s = $(python3 -c "print(f'{$s / $(secs "$T/$v.err"):.1f} steps/s, {$(cat "$T/$v.err.cpu") / $s * 1000:.0f} CPU s per 1000 steps')")  $note"
}

for r in $(seq "$ROUNDS"); do
  for v in plain record foxglove client; do one $v $r | tee -a "$T/all.txt"; done
done
python3 - "$T/all.txt" <<'PY'
import re, sys, collections
rates, cpus = collections.defaultdict(list), collections.defaultdict(list)
for line in open(sys.argv[1]):
    m = re.match(r"(\w+) round (\d+): .*= ([0-9.]+) steps/s, ([0-9.]+) CPU s", line)
    if m:
        rates[m.group(1)].append((int(m.group(2)), float(m.group(3))))
        cpus[m.group(1)].append((int(m.group(2)), float(m.group(4))))
plain, plain_cpu = dict(rates["plain"]), dict(cpus["plain"])
for v, rs in rates.items():
    ratios = sorted(x / plain[r] for r, x in rs)
    cr = sorted(x / plain_cpu[r] for r, x in cpus[v])
    print(f"{v:9s} {min(x for _, x in rs):6.1f}-{max(x for _, x in rs):6.1f} steps/s, "
          f"{ratios[len(ratios) // 2]:.2f}x of plain (median; {ratios[0]:.2f}-{ratios[-1]:.2f}, same round); "
          f"CPU {cr[len(cr) // 2]:.2f}x of plain (median; {cr[0]:.2f}-{cr[-1]:.2f})")
PY
