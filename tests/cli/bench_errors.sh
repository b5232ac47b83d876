#!/usr/bin/env bash
# `feudalnav bench` errors: a malformed config names file:line:column and what
# is wrong; a failed episode is reported, counted in the table, retried on
# resume, and makes the exit code non-zero; usage errors exit 2.
set -euo pipefail
F=$(realpath "$1"); ROOT=$(realpath "$2"); T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
source "$(dirname "$0")/bench_common.sh"
make_bench_set "$T" 1
cd "$T" && ln -s "$ROOT/graphs" graphs  # configs below name paths relative to where bench runs, as users do

expect_config_error() {  # NAME MESSAGE: the config $T/NAME.yaml is refused with MESSAGE
  if "$F" bench "$T/$1.yaml" > /dev/null 2> "$T/err"; then echo "$1: accepted"; exit 1; fi
  grep -qF -- "$2" "$T/err" || { echo "$1: expected '$2', got:"; cat "$T/err"; exit 1; }
}
cat > "$T/typo.yaml" <<YAML
name: x
episodes: {dir: $T/ep, per_category: 1}
graph:
  - $ROOT/graphs/baselines/oracle.yaml
YAML
expect_config_error typo "typo.yaml:3:1: error: unknown key 'graph' in the benchmark config"
expect_config_error typo "typo.yaml:1:1: error: no 'graphs'"
cat > "$T/values.yaml" <<YAML
episodes: {dir: ep, per_category: lots}
threads: -3
graphs:
  - missing.yaml
  - {name: x}
  - {file: graphs/baselines/oracle.yaml, set: {width: 3}}
YAML
expect_config_error values "values.yaml:1:35: error: 'episodes.per_category' must be an integer"
expect_config_error values "values.yaml:2:10: error: 'threads' is -3, outside [0, 1024]"
expect_config_error values "values.yaml:4:5: error: graph file 'missing.yaml' does not exist"
expect_config_error values "values.yaml:5:5: error: graph entry has no 'file'"
expect_config_error values "values.yaml:6:48: error: 'set' key 'width' is not ACTOR.PARAM"
printf 'graphs: [graphs/baselines/oracle.yaml]\ncompare: [[oracle, twin], [oracle]]\n' > "$T/compare.yaml"
expect_config_error compare "compare.yaml:2:11: error: 'compare' names 'twin', which is neither in 'graphs' nor in 'seed_groups'"
expect_config_error compare "compare.yaml:2:27: error: a 'compare' entry must be a pair of graph names [A, B]"
cat > "$T/seeds.yaml" <<YAML
graphs: [graphs/baselines/oracle.yaml, {file: graphs/baselines/oracle.yaml, name: oracle2}]
seed_groups:
  one: [oracle]
  oracle: [oracle, oracle2]
  twice: [oracle, oracle]
  stranger: [oracle, twin]
  [a]: [oracle, oracle2]
compare: [[good, oracle]]
YAML
expect_config_error seeds "seeds.yaml:3:8: error: seed group 'one' must list at least two graph names"
expect_config_error seeds "seeds.yaml:4:3: error: seed group 'oracle' has a graph's name"
expect_config_error seeds "seeds.yaml:5:19: error: seed group 'twice' names graph 'oracle' twice"
expect_config_error seeds "seeds.yaml:6:22: error: seed group 'stranger' names graph 'twin', which 'graphs' does not have"
expect_config_error seeds "seeds.yaml:7:3: error: a seed group's name must be a word of 1 to 64 characters"
expect_config_error seeds "seeds.yaml:8:11: error: 'compare' names 'good', which is neither in 'graphs' nor in 'seed_groups'"
long=$(printf 'n%.0s' $(seq 300))
printf 'graphs:\n  - ""\n  - {file: graphs/baselines/oracle.yaml, name: %s}\n' "$long" > "$T/names.yaml"
expect_config_error names "names.yaml:2:5: error: graph entry names an empty file"
expect_config_error names "names.yaml:3:5: error: graph name 'nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn...' is 300 characters long, more than 64"
printf 'name: x\n? [a]\n: 1\ngraphs:\n  - {file: graphs/baselines/oracle.yaml, set: {? {a: 1} : 2}}\n' > "$T/keys.yaml"
expect_config_error keys "keys.yaml:2:3: error: a key in the benchmark config is not a name"
expect_config_error keys "keys.yaml:5:50: error: a key in 'set' is not a name (a list or map used as a key)"
# Keys are read as graphs read them: a key given twice is refused, not the last one silently kept.
printf 'seed: 1\nseed: 2\ngraphs:\n  - {file: graphs/baselines/oracle.yaml, set: {sim.width: 160, sim.width: 320}}\n' > "$T/twice.yaml"
expect_config_error twice "twice.yaml:2:1: error: duplicate key 'seed' in the benchmark config"
expect_config_error twice "twice.yaml:4:64: error: duplicate key 'sim.width' in 'set'"
printf 'graphs: [a\n' > "$T/syntax.yaml"
expect_config_error syntax "syntax.yaml:2:1: error: YAML syntax"
cat > "$T/param.yaml" <<YAML
episodes: {dir: $T/ep, per_category: 1}
graphs:
  - {file: $ROOT/graphs/baselines/oracle.yaml, set: {sim.widht: 3}}
YAML
col=$(( 60 + ${#ROOT} ))  # the value's column moves with the repository's path
expect_config_error param "param.yaml:3:$col: error: actor 'sim' (ImageGoalSim) has no parameter 'widht' (fix: did you mean 'width'?)"
cat > "$T/actors.yaml" <<YAML
episodes: {dir: ep, per_category: 1}
graphs:
  - {file: graphs/baselines/oracle.yaml, set: {simulator.width: 3}}
  - graphs/examples/counter_chain.yaml
YAML
expect_config_error actors "actors.yaml:3:65: error: 'set' simulator.width: the graph graphs/baselines/oracle.yaml has no actor 'simulator'"
expect_config_error actors "actors.yaml:4:5: error: graph graphs/examples/counter_chain.yaml has no ImageGoalSim actor"
cat > "$T/many.yaml" <<YAML
episodes: {dir: $T/ep, per_category: 5}
graphs: [$ROOT/graphs/baselines/oracle.yaml]
YAML
expect_config_error many "has 1 straight_easy episodes, fewer than per_category = 5"

# An episode whose goal cannot be reached fails (the simulator says why); the others run.
cp -r "$T/ep" "$T/bad"
gzip -dc "$T/ep/curved_easy.json.gz" | sed 's/"goals":\[{"position":\[[^]]*\]/"goals":[{"position":[900.0,0.0,900.0]/' \
  | gzip > "$T/bad/curved_easy.json.gz"
sed "s|$T/ep|$T/bad|" "$T/bench.yaml" > "$T/bad.yaml"
set +e
"$F" bench "$T/bad.yaml" --out "$T/badout" > /dev/null 2> "$T/err"; rc=$?
set -e
[ $rc -eq 1 ] || { echo "a failed episode gave exit $rc"; cat "$T/err"; exit 1; }
grep -q "FAILED oracle episode 3 (curved_easy): .*the goal cannot be reached" "$T/err" || { cat "$T/err"; exit 1; }
grep -q "bench: 10 episodes scored, 2 failed" "$T/err" || { cat "$T/err"; exit 1; }
grep -q '"failed": 1' "$T/badout/table.json" && grep -q "Some episodes failed" "$T/badout/table.md"
# The resume retries the failed episodes (and only them).
set +e
"$F" bench "$T/bad.yaml" --out "$T/badout" > /dev/null 2> "$T/err"; rc=$?
set -e
[ $rc -eq 1 ] && grep -q "2 to run, 10 done before" "$T/err" || { echo "failed episodes not retried"; cat "$T/err"; exit 1; }

# A graph that stops before the simulator ends an episode leaves it unscored: a failure, said so.
sed 's/max_ticks: 510/max_ticks: 5/' "$ROOT/graphs/baselines/oracle.yaml" > "$T/short.yaml"
cat > "$T/short_bench.yaml" <<YAML
episodes: {dir: ep, per_category: 1}
graphs: [short.yaml]
YAML
set +e
"$F" bench "$T/short_bench.yaml" --out "$T/shortout" --quiet > /dev/null 2> "$T/err"; rc=$?
set -e
[ $rc -eq 1 ] || { echo "unscored episodes gave exit $rc"; exit 1; }
grep -q "FAILED oracle episode 0 (straight_easy): the judge reported no success/spl: the episode ended (max_ticks, tick 5).*raise the graph's max_ticks" "$T/err" || { cat "$T/err"; exit 1; }

# Two benches never append to one results file: the second is refused while the first holds OUT/.lock.
mkdir -p "$T/busy"; exec 9> "$T/busy/.lock"; flock 9  # this shell stands in for the first bench
set +e
"$F" bench "$T/bench.yaml" --out "$T/busy" > /dev/null 2> "$T/err"; rc=$?
set -e
exec 9>&-
[ $rc -eq 1 ] && grep -q "another feudalnav bench is writing $T/busy" "$T/err" || { echo "second bench not refused ($rc)"; cat "$T/err"; exit 1; }

# Usage errors: exit 2 with a one-line reason.
expect_usage() {  # MESSAGE ARGS...
  local msg=$1; shift
  set +e; "$F" bench "$@" > /dev/null 2> "$T/err"; local rc=$?; set -e
  [ $rc -eq 2 ] || { echo "bench $*: exit $rc, not 2"; exit 1; }
  grep -qF -- "$msg" "$T/err" || { echo "bench $*: expected '$msg', got:"; cat "$T/err"; exit 1; }
}
expect_usage "missing CONFIG" 
expect_usage "not expected: --bogus" "$T/bench.yaml" --bogus
expect_usage "--threads: expects an integer, got 'two'" "$T/bench.yaml" --threads two
expect_usage "--shard expects I/N" "$T/bench.yaml" --shard 1
expect_usage "is not a bench output directory" --merge "$T"
"$F" bench --help | grep -q -- "--merge"
echo "cli bench errors: ok"
