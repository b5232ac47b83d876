#include "feudalnav/framework/executor.hpp"

#include <algorithm>
#include <atomic>
#include <deque>
#include <mutex>
#include <thread>

#include "feudalnav/framework/core_gate.hpp"
#include "feudalnav/framework/dds_security.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/recorder.hpp"
#include "feudalnav/framework/run_agreement.hpp"

namespace fn {

namespace {
std::vector<std::function<void(int)>>& budget_hooks() {
  static std::vector<std::function<void(int)>> hooks;
  return hooks;
}

bool needs_dds(const GraphSpec& g, const ExecutorOptions& o) {
  if (o.taps || !o.group.empty()) return true;
  for (const auto& c : g.connections)
    if (c.transport == "dds") return true;
  return false;
}
}  // namespace

void add_thread_budget_hook(std::function<void(int)> hook) { budget_hooks().push_back(std::move(hook)); }

struct Executor::Shared {
  std::unique_ptr<DdsContext> dds;
  std::unique_ptr<RunAgreement> agreement;  ///< this process's claim on its group, while it runs
  std::unique_ptr<Recorder> recorder;
  std::unique_ptr<CoreGate> gate;  ///< in-process runs: the pipelines share the cores through it
};

int resolve_threads(int requested) {
  return requested > 0 ? requested : int(std::max(1u, std::thread::hardware_concurrency()));
}

int Executor::planned_pipelines(const ExecutorOptions& o) {
  return o.pipelines > 0 ? o.pipelines : resolve_threads(o.threads);
}

Executor::Executor(const GraphSpec& graph, ExecutorOptions options)
    : graph_(graph), options_(std::move(options)), shared_(std::make_unique<Shared>()) {
  validate_graph(graph_);
  if (!options_.group.empty()) {
    const auto groups = graph_.groups();
    if (std::find(groups.begin(), groups.end(), options_.group) == groups.end()) {
      std::string list;
      for (const auto& g : groups) list += (list.empty() ? "" : ", ") + g;
      throw GraphError({{graph_.deploy_where.file.empty() ? SourceLocation{graph_.file, 0, 0} : graph_.deploy_where,
                         "unknown deploy group '" + options_.group + "'", "run one of: " + list}});
    }
    if (groups.size() == 1) options_.group.clear();  // nothing to deploy across
  }
  const int cores = resolve_threads(0);
  threads_ = resolve_threads(options_.threads);
  int k = planned_pipelines(options_);
  // Deployed runs give each pipeline its own thread: a pipeline may wait on
  // its peer pipeline in another process, and must not hold up the others.
  if (!options_.group.empty()) threads_ = k;
  for (auto& hook : budget_hooks()) hook(std::max(1, cores / std::min(threads_, k)));
  if (needs_dds(graph_, options_)) {
    // Security is a deployment's: a run in one process keeps its channels inside it.
    const std::string security =
        options_.group.empty() ? "" : options_.security_dir.empty() ? graph_.security_dir : options_.security_dir;
    dds_qos_t* qos = security.empty() ? nullptr : security_qos(security, options_.group);
    try {
      shared_->dds = std::make_unique<DdsContext>(options_.dds_domain, qos);
    } catch (const std::exception& e) {
      if (qos) dds_delete_qos(qos);
      if (qos) throw std::runtime_error(std::string(e.what()) + " with DDS Security from " + security +
                                        " (are its certificates valid and signed by its ca.pem?)");
      throw;
    }
    if (qos) dds_delete_qos(qos);
  }
  const std::string run_id = options_.run_id.empty() ? graph_.name : options_.run_id;
  run_id_ = run_id;
  if (options_.group.empty()) {
    shared_->gate = std::make_unique<CoreGate>(threads_);
    resources_.set_core_gate(shared_->gate.get());
  }
  if (!options_.record_path.empty()) shared_->recorder = std::make_unique<Recorder>(options_.record_path);
  PipelineOptions po;
  po.group = options_.group;
  po.run_id = run_id;
  po.digest = options_.digest;
  po.profile = options_.profile;
  po.taps = options_.taps;
  po.peer_timeout = options_.peer_timeout;
  if (shared_->recorder) po.observers.push_back(shared_->recorder.get());
  for (const auto& o : options_.observers) po.observers.push_back(o.get());
  if (!options_.replay_actors.empty()) {
    if (options_.replay_path.empty()) throw std::runtime_error("replacing actors needs a recording to replay");
    for (const auto& a : options_.replay_actors)
      if (!graph_.find_actor(a))
        throw GraphError({{{graph_.file, 0, 0}, "cannot replay unknown actor '" + a + "'", "name actors of the graph"}});
    po.replay.recording = ReplayIndex::load(options_.replay_path);
    po.replay.actors.insert(options_.replay_actors.begin(), options_.replay_actors.end());
  }
  for (int i = 0; i < k; ++i)
    pipelines_.push_back(std::make_unique<Pipeline>(graph_, std::uint32_t(i), resources_, shared_->dds.get(), po));
}

Executor::~Executor() = default;

std::vector<EpisodeResult> Executor::run(const std::vector<EpisodeInfo>& episodes,
                                         const std::function<void(const EpisodeResult&)>& on_result) {
  std::mutex mutex;
  std::vector<EpisodeResult> results;
  std::atomic<bool> stop{false};
  auto deliver = [&](EpisodeResult r) {
    std::lock_guard<std::mutex> lock(mutex);
    if (on_result) on_result(r);
    results.push_back(std::move(r));
  };
  auto abort_with = [&](const std::string& why) {
    std::lock_guard<std::mutex> lock(mutex);
    if (aborted_.empty()) aborted_ = why;
    stop = true;
  };

  if (!options_.group.empty()) {
    // Every process of the run agrees on what it runs before the first episode.
    RunSettings settings = options_.run_settings;
    settings.emplace_back("episodes", std::to_string(episodes.size()) + " (" + episodes_digest(episodes) + ")");
    settings.emplace_back("pipelines", std::to_string(pipelines_.size()));
    settings.emplace_back("graph", graph_digest(graph_));
    std::string replaced;
    for (const auto& a : options_.replay_actors) replaced += (replaced.empty() ? "" : ",") + a;
    settings.emplace_back("replayed actors", replaced.empty() ? "(none)" : replaced);
    shared_->agreement.reset();  // a previous run()'s claim
    shared_->agreement = std::make_unique<RunAgreement>(*shared_->dds, run_id_, options_.group, graph_.groups(),
                                                        std::move(settings));
    shared_->agreement->agree(options_.peer_timeout);
    std::vector<std::thread> threads;
    for (auto& p : pipelines_) {
      std::vector<std::uint64_t> plan;
      for (std::size_t e = p->index(); e < episodes.size(); e += pipelines_.size()) plan.push_back(episodes[e].id);
      p->set_episode_plan(std::move(plan));
      p->join_run(shared_->agreement.get());
    }
    for (auto& p : pipelines_) {
      Pipeline* pipe = p.get();
      threads.emplace_back([&, pipe] {
        try {
          pipe->wait_for_readers(options_.peer_timeout);
          for (std::size_t e = pipe->index(); e < episodes.size() && !stop; e += pipelines_.size())
            deliver(pipe->run_episode(episodes[e]));
        } catch (const std::exception& ex) {
          abort_with(ex.what());
        }
      });
    }
    for (auto& t : threads) t.join();
  } else {
    // Each pipeline on a thread of its own, all over the executor's cores
    // (CoreGate): with more pipelines than cores, the extra ones keep work
    // ready and their network requests join batches. Episodes come from a
    // shared queue, so a pipeline that finishes early takes the next one.
    std::deque<const EpisodeInfo*> queue;
    for (const auto& e : episodes) queue.push_back(&e);
    for (auto& p : pipelines_) p->wait_for_readers(options_.peer_timeout);
    std::vector<std::thread> threads;
    shared_->gate->add_runners(int(pipelines_.size()));
    for (auto& p : pipelines_) {
      Pipeline* pipe = p.get();
      threads.emplace_back([&, pipe] {
        shared_->gate->enter();
        for (;;) {
          const EpisodeInfo* ep = nullptr;
          {
            std::lock_guard<std::mutex> lock(mutex);
            if (queue.empty() || stop) break;
            ep = queue.front();
            queue.pop_front();
          }
          try {
            deliver(pipe->run_episode(*ep));
          } catch (const std::exception& ex) {
            abort_with(ex.what());
          }
        }
        shared_->gate->leave();
      });
    }
    for (auto& t : threads) t.join();
  }
  std::sort(results.begin(), results.end(),
            [](const EpisodeResult& a, const EpisodeResult& b) { return a.episode.id < b.episode.id; });
  return results;
}

std::map<std::string, std::uint64_t> Executor::ignored() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& p : pipelines_)
    for (const auto& [channel, n] : p->ignored()) out[channel] += n;
  return out;
}

std::map<std::string, std::uint64_t> Executor::foreign() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& p : pipelines_)
    for (const auto& [channel, n] : p->foreign()) out[channel] += n;
  return out;
}

std::map<std::string, std::pair<double, std::string>> Executor::blocked_writes() const {
  std::map<std::string, std::pair<double, std::string>> out;
  for (const auto& p : pipelines_)
    for (const auto& [topic, b] : p->blocked_writes()) {
      auto& o = out[topic];
      o.first += b.first;
      if (!b.second.empty()) o.second = b.second;
    }
  return out;
}

std::map<std::string, std::uint64_t> Executor::dropped() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& p : pipelines_)
    for (const auto& [k, v] : p->dropped()) out[k] += v;
  return out;
}

std::vector<EpisodeInfo> make_episodes(int count, std::uint64_t seed, std::uint64_t first_id, const std::string& spec) {
  std::vector<EpisodeInfo> out;
  for (int i = 0; i < count; ++i) {
    EpisodeInfo e;
    e.id = first_id + std::uint64_t(i);
    // SplitMix64 of (seed, id): independent, reproducible per-episode seeds.
    std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (e.id + 1);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    e.seed = z ^ (z >> 31);
    e.spec = spec;
    out.push_back(e);
  }
  return out;
}

}  // namespace fn
