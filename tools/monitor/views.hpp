// The drawn views of a running FeudalNav graph, per pane (a pipeline, or in a
// monitor beside a tapped run, an episode in progress): the observation with
// the worker grid and the waypoint, the goal image, the memory proxy map, and
// the top-down map with the trajectory so far; plus each pane's progress and
// the run's running success and SPL. The monitor page and the Foxglove
// connection show them.
//
// Watching is not the agent: the top-down map and the scores come from the
// simulator's ground truth. Observing costs the run one lock and a few
// pointer copies per message; drawing and JPEG encoding happen on the views'
// own thread, at most `fps` times a second, for panes that changed.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "feudalnav/framework/channel_observer.hpp"
#include "feudalnav/framework/foxglove_server.hpp"
#include "feudalnav/framework/graph.hpp"

namespace fn::tools {

class LiveViews : public ChannelObserver {
 public:
  /// How messages find their pane: by the pipeline that wrote them (in the
  /// run's process), or by episode (a monitor reading taps, which carry no
  /// pipeline: an episode takes a free pane and keeps it until it finishes).
  enum class Keying { kPipeline, kEpisode };

  /// The views, in the order of their indexes in ViewListener.
  static const std::vector<std::string>& view_names();

  /// Finds the simulator, waypoint and map channels of `graph` by actor type.
  LiveViews(const GraphSpec& graph, int panes, std::size_t episodes_total, Keying keying, double fps = 4.0);
  ~LiveViews() override;

  void on_message(std::uint32_t pipeline, const std::string& channel, const MessageType& type,
                  const std::shared_ptr<const void>& message) override;

  /// Called on the views' thread with each newly drawn view as JPEG.
  using ViewListener = std::function<void(int pane, int view, std::uint64_t episode, const std::string& jpeg)>;
  /// Called on the views' thread after each round of drawing, with status_json().
  using StatusListener = std::function<void(const std::string& json)>;
  /// Whether a listener wants a view of a pane now (someone watches it);
  /// views nobody wants are not drawn.
  using ViewWanted = std::function<bool(int pane, int view)>;
  /// Listeners are added before the run starts.
  void add_view_listener(ViewListener listener, ViewWanted wanted);
  void add_status_listener(StatusListener listener);
  /// Progress of every pane and the run's running scores, as one JSON object.
  std::string status_json() const;
  /// Episodes whose spec picks an entry of the episode list (`run
  /// --episodes-file`): episode id -> list index. Others use id modulo the
  /// list's size, as the simulator does.
  void set_episode_index(std::map<std::uint64_t, std::size_t> index);
  /// Whether each view (view_names() order) can ever be drawn for this graph:
  /// it has the channels the view is drawn from (a simulator for the
  /// observation and the goal, a memory proxy map for the map, an episode list
  /// the simulator names for the top-down view).
  std::vector<bool> drawable() const;
  /// The channels these views read ("actor.port"), for a monitor that taps them.
  std::vector<std::string> channels() const;
  int panes() const;
  /// Draws every pane now and stops drawing (also done by the destructor).
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Offers the drawn views on a Foxglove connection too, as
/// /pK/views/VIEW (foxglove::CompressedImage, JPEG), sent only while subscribed;
/// only the views the graph can fill (LiveViews::drawable) are advertised.
/// The views keep the server alive until their thread has stopped.
void connect_views_to_foxglove(LiveViews& views, std::shared_ptr<FoxgloveServer> foxglove, int panes);

}  // namespace fn::tools
