#!/usr/bin/env bash
# DDS throughput of 640x480 RGB-D frames (2,150,400 bytes) between two
# processes: FeudalNav's channel (framework_bench BM_DdsFrameTwoProcesses/7)
# beside Cyclone's own ddsperf at the same payload, interleaved in one run so
# that machine noise hits both. Prints samples/s of each and the ratio.
#   usage: benchmarks/dds_vs_ddsperf.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
BUILD=${1:-build}
ROUNDS=${2:-3}
SIZE=2150400
command -v ddsperf >/dev/null || { echo "ddsperf not found (apt-get install cyclonedds-tools)"; exit 1; }
for r in $(seq 1 "$ROUNDS"); do
  ours=$("$BUILD/benchmarks/framework_bench" --benchmark_filter='BM_DdsFrameTwoProcesses/7/' --benchmark_format=json 2>/dev/null |
         python3 -c 'import json,sys; print(json.load(sys.stdin)["benchmarks"][0]["frames_per_s"])')
  log=$(mktemp)
  ddsperf -D 8 -k all sub > "$log" 2>&1 &
  sub=$!
  sleep 0.5
  ddsperf -D 8 -k all pub size $SIZE > /dev/null 2>&1 || true
  wait $sub || true
  # mean of the per-second rates after the first two seconds (start-up)
  theirs=$(grep "size $SIZE" "$log" | awk '{for(i=1;i<=NF;i++) if($i=="rate") print $(i+1)*1000}' | tail -n +3 |
           awk '{s+=$1; n++} END {if (n) printf "%.1f", s/n; else print 0}')
  rm -f "$log"
  python3 -c "o=$ours; t=$theirs; print(f'round $r: feudalnav {o:.1f} frames/s, ddsperf {t:.1f} samples/s, ratio {o/t if t else float(\"nan\"):.2f}')"
done
