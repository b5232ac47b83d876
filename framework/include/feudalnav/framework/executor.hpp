// The executor: K pipelines (graph instances), each on a thread of its own,
// sharing N cores through a gate (core_gate.hpp), pulling episodes from a
// shared queue and delivering each result as soon as its episode completes. Read-only resources (resources()) are shared by all
// pipelines.
//
// In a deployed run (options.group set) each process runs one group, and the
// processes must agree on who runs what: pipeline i then runs episodes
// i, i+K, i+2K ... in order, each pipeline on its own thread.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/channel_observer.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/framework/pipeline.hpp"
#include "feudalnav/framework/resources.hpp"

namespace fn {

/// A count of threads or cores as users give it (`--threads`): 0 or less is this machine's cores.
int resolve_threads(int requested);

struct ExecutorOptions {
  int threads = 0;    ///< cores the pipelines share; 0 = the machine's (resolve_threads)
  int pipelines = 0;  ///< 0 = as many as cores
  std::string group;  ///< deploy group of this process; "" = the whole graph
  std::string run_id; ///< shared by the processes of one run; "" = graph name
  bool digest = false;
  bool profile = false;  ///< per-actor CPU seconds in each result (PipelineOptions::profile)
  bool taps = false;
  int dds_domain = 0;
  /// DDS Security directory (dds_security.hpp) for a deployed run; "" = the
  /// graph's `security:`, if any. This process uses the identity of its group.
  std::string security_dir;
  std::chrono::milliseconds peer_timeout{30000};
  std::string record_path;  ///< record every channel to this MCAP file when set
  /// Watch every channel of this process's actors (channel_observer.hpp):
  /// live views, the monitor page. Shared with the caller, who keeps it.
  std::vector<std::shared_ptr<ChannelObserver>> observers;
  std::string replay_path;  ///< recording to replay ...
  std::vector<std::string> replay_actors;  ///< ... in place of these actors
  /// Settings of the caller that change results (e.g. the seed), compared
  /// before the executor's own (graph, episodes, pipelines) when the deploy
  /// groups of a run agree (run_agreement.hpp).
  std::vector<std::pair<std::string, std::string>> run_settings;
};

/// Called before pipelines start with the number of threads each library may
/// use inside one firing (1 when pipelines fill the cores), so that the pool,
/// not libtorch or OpenCV, owns the cores. Actor libraries add their hook.
void add_thread_budget_hook(std::function<void(int threads_per_firing)> hook);

class Executor {
 public:
  /// Validates the graph and builds the pipelines (throws GraphError / runtime_error).
  Executor(const GraphSpec& graph, ExecutorOptions options);
  ~Executor();

  /// Runs the episodes; `on_result` is called (one at a time) as each
  /// completes. Returns every result, ordered by episode id. A peer loss
  /// stops the run: results so far are returned and `aborted()` says why.
  std::vector<EpisodeResult> run(const std::vector<EpisodeInfo>& episodes,
                                 const std::function<void(const EpisodeResult&)>& on_result = {});
  const std::string& aborted() const { return aborted_; }
  /// How many pipelines an executor with these options will run (before it
  /// exists: observers that lay out per-pipeline views need it).
  static int planned_pipelines(const ExecutorOptions& options);
  Resources& resources() { return resources_; }
  int threads() const { return threads_; }
  int pipelines() const { return int(pipelines_.size()); }
  /// Queue drops per channel summed over pipelines.
  std::map<std::string, std::uint64_t> dropped() const;
  /// DDS samples dropped on arrival in a deployed run (for episodes no pipeline
  /// here runs next, or ticks far ahead), per channel, summed over pipelines.
  std::map<std::string, std::uint64_t> ignored() const;
  /// DDS samples and lockstep records dropped on arrival in a deployed run
  /// because no process of the run wrote them, per channel ("control" for
  /// lockstep records), summed over pipelines.
  std::map<std::string, std::uint64_t> foreign() const;
  /// Per DDS topic written here: seconds writes waited for readers (summed
  /// over pipelines) and the readers matched then (Pipeline::blocked_writes).
  std::map<std::string, std::pair<double, std::string>> blocked_writes() const;

 private:
  struct Shared;
  GraphSpec graph_;
  ExecutorOptions options_;
  Resources resources_;
  int threads_ = 1;
  std::unique_ptr<Shared> shared_;
  std::vector<std::unique_ptr<Pipeline>> pipelines_;
  std::string aborted_;
  std::string run_id_;  ///< the run id shared by the processes of a deployed run
};

/// `count` episodes with ids first_id.. and seeds derived from `seed`.
std::vector<EpisodeInfo> make_episodes(int count, std::uint64_t seed, std::uint64_t first_id = 0,
                                       const std::string& spec = "");

}  // namespace fn
