#include "feudalnav/learning/teleop_session.hpp"

#include <filesystem>

#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/sim/episodes.hpp"

namespace fn::learning {

TeleopSession::TeleopSession(const std::string& scene_spec, const std::string& dir, std::uint64_t seed, int width,
                             int height, int max_actions)
    : house_(scene_spec, width, height, 120), dir_(dir), width_(width), height_(height), max_actions_(max_actions) {
  std::mt19937_64 rng(seed);
  state_ = house_.random_start(rng);
  t_.env_name = sim::scene_id_for(scene_spec);
  t_.start_location = state_.position;
  t_.directory = dir;
  std::filesystem::create_directories(dir);
  render();
}

void TeleopSession::render() { house_.renderer->render(sim::Pose{state_.position, state_.yaw}, obs_); }

std::vector<std::string> TeleopSession::click(float x, float y) {
  if (finished()) return {};
  x = std::clamp(x, 0.0f, float(width_) - 1), y = std::clamp(y, 0.0f, float(height_) - 1);
  history_.push_back({state_, t_.actions.size(), t_.landmarks.size()});
  LavnFrame f;
  f.id = int(t_.frames.size()) + 1;
  f.location = state_.position;
  f.orientation = state_.yaw;
  f.click_x = x, f.click_y = y;
  f.reason = "teleoperation";
  write_frame_images(dir_, f, width_, height_, obs_.rgb.data(), obs_.depth.data());
  t_.frames.push_back(f);
  for (auto m : pending_) m.frame = f.id, t_.landmarks.push_back(m);
  pending_.clear();
  std::vector<std::string> taken;
  for (std::uint8_t code : agent::grid_actions(x, y, width_, height_)) {
    if (actions_left() <= 0) break;
    const auto a = static_cast<sim::Action>(code);
    state_ = sim::step(house_.grid, state_, a, sim::AgentConfig{}).state;
    t_.actions.emplace_back(sim::action_name(a));
    taken.push_back(t_.actions.back());
  }
  render();
  return taken;
}

void TeleopSession::landmark(float x, float y) {
  if (!finished()) pending_.push_back({std::clamp(x, 0.0f, float(width_) - 1), std::clamp(y, 0.0f, float(height_) - 1), 0});
}

bool TeleopSession::undo() {
  if (history_.empty()) return false;
  const Undo u = history_.back();
  history_.pop_back();
  state_ = u.state;
  t_.actions.resize(u.actions);
  t_.landmarks.resize(u.landmarks);
  t_.frames.pop_back();  // its images are overwritten by the next click
  pending_.clear();
  stopped_ = false;
  render();
  return true;
}

void TeleopSession::stop() {
  if (finished()) return;
  t_.actions.emplace_back("stop");
  stopped_ = true;
}

void TeleopSession::save() const { write_worker_graph(t_, dir_); }

}  // namespace fn::learning
