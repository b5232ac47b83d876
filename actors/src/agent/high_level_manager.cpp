// MemoryProxyMap actor (the high-level manager): encodes the observation with
// a learned encoder (a model file), clusters the features by alpha, lays the
// cluster centres out with Isomap and publishes the map image at the size
// WayNet expects (memory_proxy_map.hpp has the rules). No graph, no odometry,
// no metric map: only features of what the agent saw. Its clock is its own
// (`every: k` in the graph); the map is sample-and-hold between firings.
#include <Eigen/Core>

#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/actors/agent/net_input.hpp"
#include "agent/shared_net.hpp"
#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::actors {
namespace {

class MemoryProxyMapActor : public Actor {
 public:
  Param<std::string> encoder{this, "encoder", Required{}, "encoder model file (kind encoder)"};
  Param<double> alpha{this, "alpha", 300, "MSE of features under which an observation joins a cluster", Range{0, 1e12}};
  Param<int> neighbours{this, "neighbours", 5, "k of Isomap's neighbour graph", Range{1, 100}};
  Param<int> map_width{this, "map_width", 128, "map image width (WayNet's input width)", Range{16, 2048}};
  Param<int> map_height{this, "map_height", 96, "map image height", Range{16, 2048}};
  Param<int> max_clusters{this, "max_clusters", 360, "at most this many clusters; then features join the nearest (colours are unique up to 360)", Range{1, 360}};

  // Off by default: on 2 cores a batch runs on one core while the other waits (docs/BENCHMARKS.md).
  Param<bool> batched{this, "batched", false, "join other pipelines' samples into one forward pass (same results)"};

  Input<fn_Image> rgb{this, "rgb"};
  Input<fn_Image> depth{this, "depth", Optional{}};
  Output<fn_Image> map{this, "map"};

  bool is_agent() const override { return true; }

  void configure(Resources& resources) override {
    net_ = std::make_unique<agent::SharedNet>(resources, *encoder, "encoder", *batched);
    agent::MpmConfig c;
    c.alpha = *alpha;
    c.neighbours = *neighbours;
    c.map_width = *map_width;
    c.map_height = *map_height;
    c.max_clusters = *max_clusters;
    mpm_ = std::make_unique<agent::MemoryProxyMap>(c);
  }
  void reset(const EpisodeInfo&) override { mpm_->clear(); }

  void fire(FireContext&) override {
    const auto obs = rgb.latest();
    if (!obs) throw std::runtime_error(name() + ": no observation");
    const nets::NetSpec& s = net_->spec();
    input_.clear();
    agent::append_frame(*obs, depth.latest().get(), nullptr, s.input_channels(), s.input_width, s.input_height, input_);
    const std::vector<float> f = net_->run(input_);
    mpm_->add(Eigen::Map<const Eigen::VectorXf>(f.data(), long(f.size())));
    auto img = make_image(std::uint32_t(*map_width), std::uint32_t(*map_height), 3, 0);
    const std::vector<std::uint8_t> drawn = mpm_->draw();
    std::copy(drawn.begin(), drawn.end(), pixels(*img));
    map.write(img);
  }

 private:
  std::unique_ptr<agent::SharedNet> net_;
  std::unique_ptr<agent::MemoryProxyMap> mpm_;
  std::vector<float> input_;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::MemoryProxyMapActor, "MemoryProxyMap",
                         "agent (high level): learned-feature clusters drawn as a memory proxy map image");
