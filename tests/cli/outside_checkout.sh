#!/usr/bin/env bash
# A project of one's own, outside the checkout and run from elsewhere: a graph's parameters and a
# bench config's graphs and episodes are found beside the file that names them (falling back to
# the working directory), so no symlinks into the working directory are needed.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/project/sets" "$T/elsewhere"
"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/project/sets/mine" > /dev/null 2>&1
cat > "$T/project/oracle.yaml" <<YAML
extends: $ROOT/graphs/baselines/oracle.yaml
name: my_oracle
set: {sim.episodes: sets/mine, sim.width: 64, sim.height: 48}
YAML
cat > "$T/project/bench.yaml" <<'YAML'
name: mine
episodes: {dir: sets/mine, per_category: 1}
graphs: [oracle.yaml]
maps: {episodes: 0, videos: 0}
YAML
cd "$T/elsewhere"
"$F" validate ../project/oracle.yaml > /dev/null
"$F" run ../project/oracle.yaml --episodes 2 --out r.jsonl --quiet 2> run.err || { cat run.err; exit 1; }
[ "$(grep -c '"success":1' r.jsonl)" -eq 2 ] || { cat r.jsonl; exit 1; }
"$F" bench ../project/bench.yaml --out out --quiet > bench.out 2> bench.err || { cat bench.err; exit 1; }
grep -q '"episodes": "../project/sets/mine"' out/bench.json || { cat out/bench.json; exit 1; }
[ "$(wc -l < out/results.jsonl)" -eq 6 ] || { echo "bench ran $(wc -l < out/results.jsonl) episodes, not 6"; exit 1; }
# A path that names nothing beside the file is taken from the working directory, as before.
mkdir -p sets && cp -r "$T/project/sets/mine" sets/here
sed 's#sets/mine#sets/here#' ../project/oracle.yaml > ../project/here.yaml
"$F" run ../project/here.yaml --episodes 1 --out r2.jsonl --quiet 2> /dev/null
grep -q '"success":1' r2.jsonl
echo "cli outside the checkout: ok"
