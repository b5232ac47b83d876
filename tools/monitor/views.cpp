#include "monitor/views.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/eval/maps.hpp"
#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/actors/sim_assets.hpp"

namespace fn::tools {

namespace {
using eval::EpisodeDrawer;
enum View { kObservation, kGoal, kMap, kTopDown, kViews };
constexpr double kDefaultSuccessDistance = 1.0;  // ImageGoalJudge's default success_distance
constexpr std::uint64_t kNoEpisode = ~std::uint64_t(0);

/// The first actor of `type`, or "".
std::string actor_of_type(const GraphSpec& g, const std::string& type) {
  for (const auto& a : g.actors)
    if (a.type == type) return a.name;
  return "";
}

cv::Mat to_bgr(const fn_Image& img) {
  if (img.encoding != 0 || img.width == 0 || img.height == 0) return {};
  cv::Mat m(int(img.height), int(img.width), CV_8UC(int(img.channels)), const_cast<std::uint8_t*>(pixels(img)));
  cv::Mat out;
  if (img.channels == 3) cv::cvtColor(m, out, cv::COLOR_RGB2BGR);
  else if (img.channels == 1) cv::cvtColor(m, out, cv::COLOR_GRAY2BGR);
  else if (img.channels == 4) cv::cvtColor(m, out, cv::COLOR_RGBA2BGR);
  return out;
}

std::string jpeg(const cv::Mat& m) {
  std::vector<unsigned char> buf;
  cv::imencode(".jpg", m, buf, {cv::IMWRITE_JPEG_QUALITY, 80});
  return std::string(buf.begin(), buf.end());
}

struct Pane {
  std::uint64_t episode = kNoEpisode;
  std::uint32_t tick = 0;
  std::shared_ptr<const void> rgb, goal, map;
  fn_Waypoint waypoint{};
  bool has_waypoint = false;
  fn_GroundTruth truth{};
  bool has_truth = false;
  std::vector<Eigen::Vector3f> trajectory;
  std::set<int> dirty;
  std::chrono::steady_clock::time_point touched{};
};
}  // namespace

struct LiveViews::Impl {
  GraphSpec graph;
  Keying keying;
  double fps;
  std::size_t total;
  std::string rgb_ch, goal_ch, truth_ch, map_ch, waypoint_ch;
  std::shared_ptr<const std::vector<sim::Episode>> episodes;
  std::map<std::uint64_t, std::size_t> episode_index;  // id -> list index, for episodes given by spec
  std::string episodes_error;
  std::unique_ptr<EpisodeDrawer> drawer;  // the views' thread only
  sim::NavGridConfig grid;                // the grid the graph's simulator judges on (its walkable, floor_band)
  double success_distance = kDefaultSuccessDistance;  // the graph's judge's, so the page scores as the judge does

  mutable std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;
  std::vector<Pane> panes;
  std::size_t finished = 0;
  double successes = 0, spl = 0;
  std::vector<std::pair<ViewListener, ViewWanted>> view_listeners;
  std::vector<StatusListener> status_listeners;
  std::thread thread;

  int pane_for(std::uint32_t pipeline, std::uint64_t episode) {
    if (keying == Keying::kPipeline) return pipeline < panes.size() ? int(pipeline) : -1;
    int best = -1;
    for (std::size_t i = 0; i < panes.size(); ++i)
      if (panes[i].episode == episode) return int(i);
    // A free pane: never used, or its episode finished; else the stalest.
    for (std::size_t i = 0; i < panes.size(); ++i) {
      const Pane& p = panes[i];
      if (p.episode == kNoEpisode || (p.has_truth && p.truth.finished)) return int(i);
      if (best < 0 || p.touched < panes[std::size_t(best)].touched) best = int(i);
    }
    return best;
  }

  void observe(std::uint32_t pipeline, const std::string& channel, const std::shared_ptr<const void>& m) {
    const fn_Stamp st = stamp_of(m.get());
    std::lock_guard<std::mutex> lock(mutex);
    const int i = pane_for(pipeline, st.episode);
    if (i < 0) return;
    Pane& p = panes[std::size_t(i)];
    if (p.episode != st.episode) {
      p = Pane{};
      p.episode = st.episode;
    }
    p.tick = std::max(p.tick, st.tick);
    p.touched = std::chrono::steady_clock::now();
    if (channel == rgb_ch) {
      p.rgb = m;
      p.dirty.insert(kObservation);
    } else if (channel == goal_ch) {
      p.goal = m;
      p.dirty.insert(kGoal);
    } else if (channel == map_ch) {
      p.map = m;
      p.dirty.insert(kMap);
    } else if (channel == waypoint_ch) {
      p.waypoint = *static_cast<const fn_Waypoint*>(m.get());
      p.has_waypoint = true;
      p.dirty.insert(kObservation);
    } else if (channel == truth_ch) {
      const auto& g = *static_cast<const fn_GroundTruth*>(m.get());
      const bool newly_finished = g.finished && !(p.has_truth && p.truth.finished);
      p.truth = g;
      p.has_truth = true;
      p.trajectory.emplace_back(float(g.position[0]), float(g.position[1]), float(g.position[2]));
      p.dirty.insert(kTopDown);
      if (newly_finished) {
        ++finished;
        const bool success = g.stopped && g.euclidean_to_goal <= success_distance;
        successes += success;
        const double longest = std::max(g.path_length, g.shortest_length);
        if (success && longest > 0) spl += g.shortest_length / longest;
      }
    }
  }

  cv::Mat draw(int view, const Pane& p) {
    switch (view) {
      case kObservation: {
        if (!p.rgb) return {};
        cv::Mat m = to_bgr(*static_cast<const fn_Image*>(p.rgb.get()));
        if (m.empty()) return m;
        const int w = m.cols, h = m.rows;
        const cv::Scalar grid(255, 255, 255);
        cv::line(m, {int(agent::kGridLeftLine * w), 0}, {int(agent::kGridLeftLine * w), h}, grid, 1);
        cv::line(m, {int(agent::kGridRightLine * w), 0}, {int(agent::kGridRightLine * w), h}, grid, 1);
        cv::line(m, {0, int(agent::kGridBottomLine * h)}, {w, int(agent::kGridBottomLine * h)}, grid, 1);
        if (p.has_waypoint) {
          // Red: WayNet's (or the learning-free manager's) choice; yellow: the goal override.
          const cv::Scalar colour = p.waypoint.source == 1 ? cv::Scalar(0, 220, 255) : cv::Scalar(40, 40, 255);
          cv::circle(m, {int(p.waypoint.x), int(p.waypoint.y)}, std::max(5, w / 60), colour, -1);
          cv::circle(m, {int(p.waypoint.x), int(p.waypoint.y)}, std::max(7, w / 45), {0, 0, 0}, 2);
        }
        return m;
      }
      case kGoal:
        return p.goal ? to_bgr(*static_cast<const fn_Image*>(p.goal.get())) : cv::Mat();
      case kMap: {
        if (!p.map) return {};
        cv::Mat m = to_bgr(*static_cast<const fn_Image*>(p.map.get()));
        if (!m.empty()) cv::resize(m, m, {}, 3, 3, cv::INTER_NEAREST);
        return m;
      }
      case kTopDown: {
        if (!episodes || p.episode == kNoEpisode || episodes->empty()) return {};
        std::size_t at = std::size_t(p.episode % episodes->size());
        if (const auto it = episode_index.find(p.episode); it != episode_index.end()) at = it->second;
        if (at >= episodes->size()) return {};
        const sim::Episode& e = (*episodes)[at];
        const sim::Image8 img = drawer->map_image(e, p.trajectory, grid);
        cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<unsigned char*>(img.rgb.data()));
        cv::Mat out;
        cv::cvtColor(rgb, out, cv::COLOR_RGB2BGR);
        return out;
      }
      default: return {};
    }
  }

  std::string status() const {
    // Non-finite numbers become null (JSON has no NaN): the page shows them as unknown.
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j = {{"graph", graph.name},
                        {"episodes", total},
                        {"finished", finished},
                        {"success", num(finished ? successes / double(finished) : 0.0)},
                        {"spl", num(finished ? spl / double(finished) : 0.0)},
                        {"panes", nlohmann::json::array()}};
    for (const Pane& p : panes) {
      // An integer id (-1: no episode yet), never a float.
      nlohmann::json q = {{"episode", p.episode == kNoEpisode ? nlohmann::json(-1) : nlohmann::json(p.episode)},
                          {"tick", p.tick}};
      if (p.has_truth) {
        q["actions"] = p.truth.actions;
        q["geodesic"] = num(p.truth.geodesic_to_goal);
        q["path"] = num(p.truth.path_length);
        q["finished"] = bool(p.truth.finished);
      }
      j["panes"].push_back(q);
    }
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }

  void loop() {
    drawer = std::make_unique<EpisodeDrawer>(40.0f, 320, 240);
    const auto period = std::chrono::duration<double>(1.0 / std::max(0.1, fps));
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wake.wait_for(lock, period, [&] { return stopping; });
      const bool last = stopping;
      // Take what changed and someone wants; draw without the lock, so the
      // run never waits on drawing. Views nobody wants stay marked, to be
      // drawn when someone does (the goal comes once an episode).
      const auto on_view = view_listeners;
      const std::vector<StatusListener> on_status = status_listeners;
      auto wanted = [&](int pane, int view) {
        for (const auto& l : on_view)
          if (l.second(pane, view)) return true;
        return false;
      };
      std::vector<std::pair<int, Pane>> work;
      for (std::size_t i = 0; i < panes.size(); ++i) {
        std::set<int> take;
        for (int v : panes[i].dirty)
          if (wanted(int(i), v)) take.insert(v);
        if (take.empty()) continue;
        work.emplace_back(int(i), panes[i]);
        work.back().second.dirty = take;
        for (int v : take) panes[i].dirty.erase(v);
      }
      const std::string st = status();
      lock.unlock();
      for (const auto& [i, pane] : work)
        for (int v : pane.dirty) {
          try {
            const cv::Mat m = draw(v, pane);
            if (m.empty()) continue;
            const std::string bytes = jpeg(m);
            for (const auto& l : on_view)
              if (l.second(i, v)) l.first(i, v, pane.episode, bytes);
          } catch (const std::exception&) {
            // A scene that cannot be drawn (or a listener that failed) leaves its view as it was.
          }
        }
      for (const auto& l : on_status) l(st);
      lock.lock();
      if (last) return;
    }
  }
};

const std::vector<std::string>& LiveViews::view_names() {
  static const std::vector<std::string> names = {"observation", "goal", "map", "topdown"};
  return names;
}

LiveViews::LiveViews(const GraphSpec& graph, int panes, std::size_t episodes_total, Keying keying, double fps)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.graph = graph;
  d.keying = keying;
  d.fps = fps;
  d.total = episodes_total;
  d.panes.resize(std::size_t(std::max(1, panes)));
  d.grid = eval::sim_grid_config(graph);
  for (const auto& a : graph.actors)
    if (a.type == "ImageGoalJudge")
      if (const auto it = a.params.find("success_distance"); it != a.params.end() && !it->second.is_list)
        d.success_distance = std::stod(it->second.scalar);  // validated by the graph's load (a number in range)
  const std::string sim = actor_of_type(graph, "ImageGoalSim");
  if (!sim.empty()) {
    d.rgb_ch = sim + ".rgb";
    d.goal_ch = sim + ".goal";
    d.truth_ch = sim + ".ground_truth";
    for (const auto& a : graph.actors)
      if (a.name == sim)
        if (const auto it = a.params.find("episodes"); it != a.params.end()) {
          try {
            Resources r;
            d.episodes = actors::episode_list(r, it->second.scalar);
          } catch (const std::exception& e) {
            d.episodes_error = e.what();  // no top-down map; the other views still work
          }
        }
  }
  if (const std::string hlm = actor_of_type(graph, "MemoryProxyMap"); !hlm.empty()) d.map_ch = hlm + ".map";
  if (const std::string worker = actor_of_type(graph, "Worker"); !worker.empty()) d.waypoint_ch = worker + ".target";
  d.thread = std::thread([&d] { d.loop(); });
}

LiveViews::~LiveViews() { stop(); }

std::vector<bool> LiveViews::drawable() const {
  const Impl& d = *impl_;
  return {!d.rgb_ch.empty(), !d.goal_ch.empty(), !d.map_ch.empty(), d.episodes && !d.episodes->empty()};
}

void LiveViews::stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  if (impl_->thread.joinable()) impl_->thread.join();
}

void LiveViews::on_message(std::uint32_t pipeline, const std::string& channel, const MessageType&,
                           const std::shared_ptr<const void>& message) {
  Impl& d = *impl_;
  if (channel != d.rgb_ch && channel != d.goal_ch && channel != d.truth_ch && channel != d.map_ch &&
      channel != d.waypoint_ch)
    return;
  d.observe(pipeline, channel, message);
}

void LiveViews::add_view_listener(ViewListener listener, ViewWanted wanted) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->view_listeners.emplace_back(std::move(listener), std::move(wanted));
}

void LiveViews::add_status_listener(StatusListener listener) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->status_listeners.push_back(std::move(listener));
}

std::string LiveViews::status_json() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->status();
}

std::vector<std::string> LiveViews::channels() const {
  std::vector<std::string> out;
  for (const std::string* c : {&impl_->rgb_ch, &impl_->goal_ch, &impl_->truth_ch, &impl_->map_ch, &impl_->waypoint_ch})
    if (!c->empty()) out.push_back(*c);
  return out;
}

int LiveViews::panes() const { return int(impl_->panes.size()); }

void LiveViews::set_episode_index(std::map<std::uint64_t, std::size_t> index) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->episode_index = std::move(index);
}

}  // namespace fn::tools
