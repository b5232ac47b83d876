#!/usr/bin/env bash
# Runs every fuzz target (or the ones named) for SECONDS each, two at a time,
# on a copy of its seed corpus; new inputs stay in WORK/<target>/corpus and a
# crash is saved as WORK/<target>/crash-* (libFuzzer's artifact). Prints each
# target's executions; exits 1 if any target found a crash, a leak, a timeout
# (an input taking > 10 s) or an input using > 2 GiB.
# Usage: tests/fuzz/run.sh FUZZ_BUILD_DIR CORPUS_DIR WORK_DIR SECONDS [TARGET...]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
FB=$1; CORPUS=$2; WORK=$3; SECONDS_EACH=$4; shift 4
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(graph episodes map mesh sample replay weights trajectory names bench_config)
# Largest input per target: big enough for its seeds' structure, small enough to stay fast.
declare -A MAX_LEN=([graph]=65536 [episodes]=65536 [map]=65536 [mesh]=65536 [sample]=65536 [replay]=262144 [weights]=131072 [trajectory]=65536 [names]=256 [bench_config]=16384)

run_one() {
  local t=$1 dir="$WORK/$1" rc
  mkdir -p "$dir/corpus"
  cp -n "$CORPUS/$t/"* "$dir/corpus/" 2> /dev/null || true
  # UBSan stops at the first report, so it fails the run as a crash would.
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" ASAN_OPTIONS="detect_leaks=1" LSAN_OPTIONS="suppressions=$HERE/lsan.supp" \
    "$FB/tests/fuzz/fuzz_$t" "$dir/corpus" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
    -max_len="${MAX_LEN[$t]}" -print_final_stats=1 -artifact_prefix="$dir/" > "$dir/log" 2>&1 && rc=0 || rc=$?
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)
  if [ $rc -eq 0 ]; then
    echo "fuzz_$t: ${execs:-?} executions in ${SECONDS_EACH} s, no crash ($(ls "$dir/corpus" | wc -l) inputs in its corpus)"
  else
    echo "fuzz_$t: FAILED (exit $rc) after ${execs:-?} executions; log $dir/log, input $(ls "$dir"/crash-* "$dir"/leak-* "$dir"/timeout-* "$dir"/oom-* 2> /dev/null | head -1)"
    grep -m5 -E "ERROR|runtime error|SUMMARY" "$dir/log" || true
  fi
  return $rc
}

status=0
pids=()
for t in "${TARGETS[@]}"; do
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}" || status=1; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
