# Shared by the bench_*.sh tests: a small episode set and a config of the two
# baselines at a low resolution, as a user would write them.
#   make_bench_set DIR PER_CATEGORY   writes DIR/ep (episodes) and DIR/bench.yaml
make_bench_set() {
  local dir=$1 n=$2
  "$F" gen-episodes --split test --per-category "$n" --houses 2 --out "$dir/ep" > /dev/null 2>&1
  cat > "$dir/bench.yaml" <<YAML
name: cli-test
episodes: {dir: $dir/ep, per_category: $n}
seed: 7
threads: 2
pipelines: 2
out: $dir/out
graphs:
  - {file: $ROOT/graphs/baselines/oracle.yaml, set: {sim.width: 160, sim.height: 120}}
  - {file: $ROOT/graphs/baselines/depth_explorer.yaml, name: explorer, set: {sim.width: 160, sim.height: 120}}
YAML
}

# Result lines without their wall time, sorted: equal for equal episodes.
results_digest() { sed 's/"wall_seconds":[^,}]*//' "$1" | sort; }

# The three table files of two output directories are byte-identical.
same_tables() {
  for f in table.json table.md table.csv; do
    cmp "$1/$f" "$2/$f" || { echo "$f differs between $1 and $2"; diff "$1/$f" "$2/$f" | head -20; return 1; }
  done
}
