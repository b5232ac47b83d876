#!/usr/bin/env bash
# The processes of a deployed run agree on what they run before the first
# episode (framework/include/feudalnav/framework/run_agreement.hpp):
# - a second run started with the same --run-id is refused, and the first run's
#   results equal a one-process run's;
# - groups started with different seeds, or different pipeline counts, are both
#   refused at once, naming the setting and both values (not the peer timeout).
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
G="$ROOT/graphs/examples/camera_split.yaml"
id="agree$$"   # other tests may run beside this one on the same DDS domain
checksums() { grep -o '"episode":[0-9]*\|"consumer.checksum":[0-9]*' "$1" | paste - - | sort -t: -k2 -n; }

"$F" run "$G" --run-id "solo$$" --episodes 80 --out solo.jsonl --quiet > /dev/null 2>&1
"$F" run "$G" --group camera --run-id "$id" --episodes 80 --out a1.jsonl --quiet > /dev/null 2> a1.err & pa=$!
"$F" run "$G" --group consumer --run-id "$id" --episodes 80 --out b1.jsonl --quiet > /dev/null 2> b1.err & pb=$!
# The second run starts, both its processes at once, when the first has agreed and
# is running (its first result is written; 80 episodes take several seconds).
for _ in $(seq 100); do [ -s b1.jsonl ] && break; sleep 0.1; done
set +e
"$F" run "$G" --group camera --run-id "$id" --episodes 80 --out a2.jsonl --quiet > /dev/null 2> a2.err & p2=$!
"$F" run "$G" --group consumer --run-id "$id" --episodes 80 --out b2.jsonl --quiet > /dev/null 2> b2.err; rb=$?
wait $p2; ra=$?
[ "$(wc -l < b1.jsonl)" -lt 80 ] || echo "warning: the first run ended before the second was refused" >&2
wait $pa; r1=$?; wait $pb; r2=$?
set -e
[ "$r1" -eq 0 ] && [ "$r2" -eq 0 ] || { echo "the first run failed"; cat a1.err b1.err; exit 1; }
[ "$ra" -ne 0 ] && [ "$rb" -ne 0 ] || { echo "the second run was not refused"; cat a2.err b2.err; exit 1; }
grep -q "another process already runs deploy group 'camera' of run '$id'" a2.err || { cat a2.err; exit 1; }
grep -q "another process already runs deploy group 'consumer' of run '$id'" b2.err || { cat b2.err; exit 1; }
[ "$(checksums b1.jsonl)" = "$(checksums solo.jsonl)" ] || { echo "the first run's results differ from one process's"; exit 1; }

refused_both() {  # NAME, then the two processes' extra options
  local name=$1 one=$2 two=$3 start=$SECONDS
  set +e
  # shellcheck disable=SC2086
  "$F" run "$G" --group camera --run-id "$id$name" --episodes 4 $one --out c.jsonl --quiet > /dev/null 2> c.err & local p=$!
  # shellcheck disable=SC2086
  "$F" run "$G" --group consumer --run-id "$id$name" --episodes 4 $two --out k.jsonl --quiet > /dev/null 2> k.err; local rk=$?
  wait $p; local rc=$?
  set -e
  # (to stderr: the caller captures stdout)
  [ "$rc" -ne 0 ] && [ "$rk" -ne 0 ] || { echo "$name: not refused" >&2; cat c.err k.err >&2; exit 1; }
  [ $((SECONDS - start)) -lt 20 ] || { echo "$name: refused only after the peer timeout" >&2; cat c.err k.err >&2; exit 1; }
  cat c.err k.err
}
out=$(refused_both seed "--seed 1" "--seed 2")
grep -q "runs with seed = 2, this process (group 'camera') with seed = 1" <<< "$out" || { echo "$out"; exit 1; }
grep -q "runs with seed = 1, this process (group 'consumer') with seed = 2" <<< "$out" || { echo "$out"; exit 1; }
out=$(refused_both pipelines "--threads 2" "--threads 3")
grep -q "pipelines = 3, this process (group 'camera') with pipelines = 2" <<< "$out" || { echo "$out"; exit 1; }
echo "deploy agreement: a second run with the same id refused, the first equal to one process; seed and pipeline differences refused on both sides"
