// ImageGoalSim: the simulator as an actor. Each episode starts at an NRNS
// episode's start pose; every tick it applies the action of the previous tick,
// renders RGB-D and publishes it; the goal image once at tick 0. The truth
// (pose, goal, distances, the shortest-path action) goes out only on the
// privileged ground_truth channel.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/framework/graph.hpp"  // fn::printable
#include "feudalnav/actors/sim_assets.hpp"

namespace fn::actors {
namespace {

/// A spec as it can be shown in one terminal line: control and non-ASCII bytes as \xNN, about 40 characters.
std::string printable(const std::string& s) { return fn::printable(s, 40); }

class ImageGoalSim : public Actor {
 public:
  Param<std::string> episodes{this, "episodes", "data/episodes/test", "episode directory or .json.gz file, or several separated by commas (one set after another)"};
  Param<int> width{this, "width", 640, "image width, pixels", Range{8, 4096}};
  Param<int> height{this, "height", 480, "image height, pixels", Range{8, 4096}};
  Param<double> hfov{this, "hfov", 120.0, "horizontal field of view, degrees", Range{10, 170}};
  Param<double> sensor_height{this, "sensor_height", 1.25, "camera height above the floor, metres", Range{0.1, 3}};
  Param<int> max_actions{this, "max_actions", 500, "episode ends after this many actions", Range{1, 100000}};
  Param<std::string> collision{this, "collision", "slide", "slide (Habitat default) or stop", OneOf{{"slide", "stop"}}};
  Param<double> noise_forward{this, "noise_forward", 0.0, "actuation noise std of move_forward, metres", Range{0, 1}};
  Param<double> noise_turn{this, "noise_turn", 0.0, "actuation noise std of turns, degrees", Range{0, 45}};
  Param<double> floor_band{this, "floor_band", 0.0,
                           "stand only on surfaces this near each storey's floor, metres (0.2: the walking surface only, "
                           "as gen-episodes --floor-band; 0: the default rule)", Range{0, 10}};
  Param<std::string> walkable{this, "walkable", "rays",
                              "where walkable surfaces come from: rays, or recast (Recast's heightfield, for meshes of "
                              "any winding; as gen-episodes --walkable)", OneOf{{"rays", "recast"}}};

  Input<fn_Action> action{this, "action"};
  Output<fn_Image> rgb{this, "rgb"};
  Output<fn_Image> depth{this, "depth"};
  Output<fn_Image> goal{this, "goal"};
  Output<fn_GroundTruth> ground_truth{this, "ground_truth", Privileged{}};

  void configure(Resources& resources) override {
    resources_ = &resources;
    list_ = episode_list(resources, *episodes);
    camera_.width = *width;
    camera_.height = *height;
    camera_.hfov_deg = float(*hfov);
    camera_.sensor_height = float(*sensor_height);
    agent_config_.collision = *collision == "slide" ? sim::CollisionMode::Slide : sim::CollisionMode::Stop;
    agent_config_.noise_forward_std = float(*noise_forward);
    agent_config_.noise_turn_std_deg = float(*noise_turn);
    sim::FollowerConfig follower;
    follower.agent = agent_config_;
    planner_ = sim::ShortestPathPlanner(follower);
  }

  void reset(const EpisodeInfo& info) override {
    std::size_t index = std::size_t(info.id % list_->size());
    if (!info.spec.empty()) {
      // Digits only: strtoull alone would take "", " 7", "-1" or a NUL byte for an index.
      const bool digits = info.spec.size() <= 18 && std::all_of(info.spec.begin(), info.spec.end(), [](char c) {
        return c >= '0' && c <= '9';
      });
      const unsigned long long i = digits ? std::stoull(info.spec) : 0;
      if (!digits || i >= list_->size())
        throw std::runtime_error("episode spec '" + printable(info.spec) + "' is not an index below " +
                                 std::to_string(list_->size()));
      index = std::size_t(i);
    }
    episode_ = &(*list_)[index];
    assets_ = scene_assets(*resources_, sim::scene_spec_for(episode_->scene_id), camera_, *floor_band,
                           sim::parse_walkable_surface(*walkable));
    grid_ = &assets_->grid_at(episode_->start_position.y());
    field_ = std::make_unique<sim::GeodesicField>(*grid_, episode_->goal_position);
    if (!std::isfinite(field_->distance(episode_->start_position)))
      throw std::runtime_error("episode " + episode_->episode_id + " of " + *episodes + ": the goal cannot be reached from the start on " +
                               episode_->scene_id + " (were the episodes made for another version of the scene? "
                               "regenerate them with `feudalnav gen-episodes`)");
    state_.position = episode_->start_position;
    state_.yaw = sim::quaternion_to_yaw(episode_->start_rotation);
    rng_.seed(info.seed);
    planner_.reset();
    actions_ = 0;
    path_length_ = 0;
    stopped_ = false;
  }

  void fire(FireContext& ctx) override {
    if (ctx.tick() == 0) {
      publish_image(goal, sim::Pose{episode_->goal_position, sim::quaternion_to_yaw(episode_->goal_rotation)}, false);
    } else {
      const Msg<fn_Action> a = action.latest();
      if (!a || a->stamp.tick + 1 != ctx.tick())
        throw std::runtime_error("no action for tick " + std::to_string(ctx.tick() - 1) +
                                 " (connect an agent's action to sim.action with delay: 1)");
      ++actions_;
      if (a->code == 0) {
        stopped_ = true;
      } else {
        const auto r = sim::step(*grid_, state_, sim::Action(a->code), agent_config_, &rng_);
        state_ = r.state;
        path_length_ += r.distance_moved;
      }
    }
    const bool finished = stopped_ || actions_ >= *max_actions;
    publish_image(rgb, sim::Pose{state_.position, state_.yaw}, true);
    publish_truth(finished);
    if (finished) ctx.end_episode(stopped_ ? "stop" : "max_actions");
  }

 private:
  /// Renders straight into the messages' buffers (no copy of the frame). The
  /// goal image has no depth message: its depth goes to a scratch buffer.
  void publish_image(Output<fn_Image>& out, const sim::Pose& pose, bool with_depth) {
    const sim::CameraConfig& cam = assets_->renderer->config();
    const auto w = std::uint32_t(cam.width), h = std::uint32_t(cam.height);
    auto img = make_image(w, h, 3, 0);
    if (with_depth) {
      auto d = make_image(w, h, 1, 1);
      assets_->renderer->render(pose, pixels(*img), depth_values(*d));
      out.write(img);
      depth.write(d);
    } else {
      scratch_depth_.resize(std::size_t(w) * h);
      assets_->renderer->render(pose, pixels(*img), scratch_depth_.data());
      out.write(img);
    }
  }

  void publish_truth(bool finished) {
    auto g = ground_truth.make();
    for (int i = 0; i < 3; ++i) {
      g->position[i] = state_.position[i];
      g->goal_position[i] = episode_->goal_position[i];
    }
    g->yaw = state_.yaw;
    g->euclidean_to_goal = (state_.position - episode_->goal_position).norm();
    g->geodesic_to_goal = field_->distance(state_.position);
    g->shortest_length = episode_->length_shortest;
    g->path_length = path_length_;
    g->actions = std::uint32_t(actions_);
    g->stopped = stopped_;
    g->finished = finished;
    g->oracle_action = std::uint8_t(planner_.next(*field_, state_));
    g->category = episode_->category ? std::uint8_t(episode_->category->index()) : 255;
    ground_truth.write(g);
  }

  Resources* resources_ = nullptr;
  std::shared_ptr<const std::vector<sim::Episode>> list_;
  sim::CameraConfig camera_;
  sim::AgentConfig agent_config_;
  const sim::Episode* episode_ = nullptr;
  std::shared_ptr<const SceneAssets> assets_;
  const sim::NavGrid* grid_ = nullptr;  ///< the storey of the episode's start, in assets_
  std::unique_ptr<sim::GeodesicField> field_;
  sim::ShortestPathPlanner planner_;  ///< the oracle's action in the ground truth: the follower's whole plans
  sim::AgentState state_;
  std::vector<float> scratch_depth_;
  std::mt19937_64 rng_;
  int actions_ = 0;
  double path_length_ = 0;
  bool stopped_ = false;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::ImageGoalSim, "ImageGoalSim",
                         "simulator: NRNS episodes, RGB-D + goal image out, actions in, privileged ground truth");
