#!/usr/bin/env bash
# `feudalnav bench --reuse DIR`: a run grown from 1 to 2 episodes per category
# on the same episode directory takes the 12 finished episodes of the small run
# (and their trajectories, so that their maps are drawn without a re-run), runs
# only the other 12, and ends with the results and tables of a fresh run. A
# graph added to the config runs alone; a graph whose overrides changed runs
# again, and says why; another seed is refused; another episode set reuses nothing.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
source "$(dirname "$0")/bench_common.sh"
make_bench_set "$T" 2
B="$T/bench.yaml"
fail() { echo "$1"; shift; for f in "$@"; do echo "--- $f"; cat "$f"; done; exit 1; }

"$F" bench "$B" --per-category 1 --maps 2 --out "$T/small" --quiet > /dev/null 2> "$T/small.err" || fail "small run" "$T/small.err"
[ "$(wc -l < "$T/small/results.jsonl")" -eq 12 ] || fail "small run: expected 12 lines" "$T/small/results.jsonl"

"$F" bench "$B" --maps 2 --out "$T/big" --reuse "$T/small" --quiet > /dev/null 2> "$T/big.err" || fail "grown run" "$T/big.err"
grep -q "reused 12 finished episodes of $T/small (oracle, explorer; episodes below 6)" "$T/big.err" || fail "no reuse line" "$T/big.err"
grep -q "; 12 to run, 12 done before" "$T/big.err" || fail "the grown run did not run only the new 12" "$T/big.err"
! grep -q "again, to draw them" "$T/big.err" || fail "episodes re-run for their maps" "$T/big.err"
ls "$T/big/maps/oracle/episode-0-"*.png "$T/big/maps/explorer/episode-1-"*.png > /dev/null || fail "no maps of reused episodes" "$T/big.err"

"$F" bench "$B" --maps 2 --out "$T/fresh" --quiet > /dev/null 2> "$T/fresh.err" || fail "fresh run" "$T/fresh.err"
diff <(results_digest "$T/fresh/results.jsonl") <(results_digest "$T/big/results.jsonl") || fail "grown and fresh results differ"
same_tables "$T/fresh" "$T/big"

# A graph added: only it runs.
sed 's/^out: .*/out: wide/' "$B" > "$T/wide.yaml"
echo "  - {file: $ROOT/graphs/baselines/oracle.yaml, name: oracle_small, set: {sim.width: 96, sim.height: 72}}" >> "$T/wide.yaml"
"$F" bench "$T/wide.yaml" --out "$T/wide" --reuse "$T/big" --quiet > /dev/null 2> "$T/wide.err" || fail "wide run" "$T/wide.err"
grep -q "reused 24 finished episodes" "$T/wide.err" && grep -q "; 12 to run, 24 done before" "$T/wide.err" ||
  fail "the added graph did not run alone" "$T/wide.err"

# An override changed: that graph runs again, and the reason is given.
sed 's/name: explorer, set: {sim.width: 160/name: explorer, set: {sim.width: 128/' "$B" > "$T/changed.yaml"
"$F" bench "$T/changed.yaml" --out "$T/changed" --reuse "$T/big" --quiet > /dev/null 2> "$T/changed.err" ||
  fail "changed run" "$T/changed.err"
grep -q "reused 12 finished episodes .*(oracle; .*not from explorer (its overrides differ)" "$T/changed.err" ||
  fail "the changed graph's results were not refused with a reason" "$T/changed.err"

# Another seed: refused, naming the directory.
sed 's/^seed: 7/seed: 8/' "$B" > "$T/seed8.yaml"
set +e
"$F" bench "$T/seed8.yaml" --out "$T/seed8" --reuse "$T/big" --quiet > /dev/null 2> "$T/seed8.err"; rc=$?
set -e
[ "$rc" -ne 0 ] && grep -q "reuse $T/big: it ran with seed 7, this run 8" "$T/seed8.err" || fail "seed 8: rc $rc" "$T/seed8.err"

# Another episode set (other houses): nothing is taken.
"$F" gen-episodes --split val --per-category 2 --houses 1 --out "$T/ep-val" > /dev/null 2>&1
sed "s|dir: $T/ep,|dir: $T/ep-val,|" "$B" > "$T/val.yaml"
"$F" bench "$T/val.yaml" --per-category 1 --out "$T/val" --reuse "$T/big" --quiet > /dev/null 2> "$T/val.err" ||
  fail "val run" "$T/val.err"
grep -q "reused 0 finished episodes .*not from every graph (its 12 episodes are not this set's first ones)" "$T/val.err" ||
  fail "another episode set was reused" "$T/val.err"
echo ok
