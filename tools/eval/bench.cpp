// `feudalnav bench CONFIG`: scores every graph of a benchmark definition
// (configs/*.yaml, docs/BENCH.md) on the same NRNS episodes, K pipelines over N
// threads, streaming each result to OUT/results.jsonl; resumes after a kill;
// writes the paper-layout table with 95 % intervals and a chart; runs one
// shard of a cluster job, and `--merge` joins the shards.
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/eval/merge.hpp"
#include "feudalnav/eval/run.hpp"
#include "feudalnav/framework/graph.hpp"

namespace fn::tools {
namespace {
using namespace fn::eval;  // the harness (eval/): this file is its command line

/// A bench run's options (bound straight to the harness's), and --merge's directories.
struct BenchOptions {
  BenchRunOptions run;
  std::vector<std::string> merge;
  bool allow_mixed_builds = false;
};

int run_bench(const std::vector<std::string>& argv) {
  BenchOptions o;
  auto app = cli::make_app(
      "bench",
      "Scores the graphs of a benchmark definition (configs/*.yaml; docs/BENCH.md) on the same NRNS episodes:\n"
      "success and SPL per category with 95 % intervals, as OUT/table.{md,csv,json} and OUT/chart.png.\n"
      "Each finished episode is appended to OUT/results.jsonl; the same command again resumes.\n"
      "  feudalnav bench CONFIG [options]\n"
      "  feudalnav bench --merge DIR... [--out DIR]   (join the shards of one benchmark)");
  app->add_option("CONFIG", o.run.config, "benchmark definition (YAML)");
  cli::out(*app, o.run.out, "output directory (default: the config's out; a shard adds /shard-I-of-N)");
  cli::threads(*app, o.run.threads)->default_str("config");
  cli::pipelines(*app, o.run.pipelines)->default_str("config");
  app->add_option("--per-category", o.run.per_category, "episodes per category (replaces the config's; {n} in its paths)")
      ->check(cli::Integer)
      ->default_str("config");
  app->add_option("--maps", o.run.maps, "top-down maps of the first M episodes of each graph")->check(cli::Integer)->default_str("config");
  app->add_option("--videos", o.run.videos, "MP4s of the first M episodes of each graph")->check(cli::Integer)->default_str("config");
  app->add_option("--shard", o.run.shard, "run shard I of N (every N-th episode from I): I/N; default from "
                                      "SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX");
  app->add_option("--shard-count", o.run.shard_count, "shard count N for SLURM_ARRAY_TASK_ID / JOB_COMPLETION_INDEX")
      ->check(cli::Integer);
  app->add_option("--merge", o.merge, "join the output directories of a benchmark's shards into one table")
      ->type_name("DIR")
      ->default_str("");
  app->add_flag("--allow-mixed-builds", o.allow_mixed_builds,
                "with --merge: join shards written by different feudalnav builds (refused by default: their results "
                "may come from different code)");
  app->add_flag("--record", o.run.record,
                "record every channel of each graph's run as MCAP, to OUT/recordings/GRAPH.mcap (GRAPH-2.mcap ... "
                "when resumed)");
  app->add_option("--compare", o.run.compare,
                  "A,B: also report graph A against graph B on the same episodes (exact McNemar, Holm, house "
                  "bootstrap); repeatable; added to the config's compare")
      ->type_name("A,B");
  app->add_option("--reuse", o.run.reuse,
                  "take the finished episodes of an earlier bench output DIR instead of running them: those of its "
                  "graphs whose files, overrides and weights are unchanged, on episodes that are this set's first "
                  "ones (a larger per_category from the same directory, or a graph added); repeatable")
      ->type_name("DIR");
  cli::quiet(*app, o.run.quiet, "no progress bar or per-episode lines (failures are still reported)");
  return cli::run("bench", *app, argv, [&] {
    if (!o.merge.empty()) {
      if (!o.run.config.empty()) throw UsageError("--merge takes output directories, not a CONFIG");
      return merge_shards(o.merge, o.run.out, o.run.compare, o.allow_mixed_builds);
    }
    if (o.run.config.empty()) throw UsageError("missing CONFIG (see --help)");
    try {
      return run_benchmark(o.run).status;
    } catch (const GraphError& e) {  // the config or a graph: printed whole, file:line each
      std::cerr << e.what() << "\n";
      return 1;
    }
  });
}

}  // namespace
FEUDALNAV_COMMAND("bench", "score graphs on NRNS episodes: table with intervals, chart, resume, shards", run_bench);
}  // namespace fn::tools
