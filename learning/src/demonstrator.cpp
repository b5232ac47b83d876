#include "feudalnav/learning/demonstrator.hpp"

#include "feudalnav/learning/house_view.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>

#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"

namespace fn::learning {
namespace {

constexpr float kPi = 3.14159265358979323846f;

struct RoomGoal {
  int room = -1;
  Eigen::Vector3f target;                       ///< the navigable cell nearest the room's centre
  std::unique_ptr<sim::GeodesicField> field;    ///< distances to target, built when first needed
  bool visited = false;
};

bool inside(const sim::Room& r, const Eigen::Vector2f& p, float margin) {
  const Eigen::Vector2f size = r.max_xz - r.min_xz;
  const float mx = std::min(margin, 0.25f * size.x()), mz = std::min(margin, 0.25f * size.y());
  return p.x() >= r.min_xz.x() + mx && p.x() <= r.max_xz.x() - mx && p.y() >= r.min_xz.y() + mz &&
         p.y() <= r.max_xz.y() - mz;
}

int room_at(const std::vector<sim::Room>& rooms, const Eigen::Vector2f& p) {
  for (std::size_t i = 0; i < rooms.size(); ++i)
    if (inside(rooms[i], p, 0.0f)) return int(i);
  return -1;
}

/// Same worker-grid cell (hence the same actions) for two clicks.
bool same_cell(float x0, float y0, float x1, float y1, int w, int h) {
  return agent::grid_actions(x0, y0, w, h) == agent::grid_actions(x1, y1, w, h);
}

}  // namespace

DemonstrationSummary demonstrate(const std::string& scene_spec, const std::string& dir, std::uint64_t seed,
                                 const DemonstratorConfig& c, const LearnerClick& learner) {
  const HouseView house(scene_spec, c.width, c.height, c.hfov_deg);
  const auto& rooms = house.scene->rooms;
  if (rooms.empty()) throw std::runtime_error(scene_spec + ": the demonstrator needs a generated house (one with rooms)");
  const sim::NavGrid& grid = house.grid;
  const sim::Renderer& renderer = *house.renderer;
  const int W = c.width, H = c.height, island = house.island;
  std::mt19937_64 rng(seed);
  sim::AgentState s = house.random_start(rng);

  std::vector<RoomGoal> goals;
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    const Eigen::Vector2f centre = 0.5f * (rooms[r].min_xz + rooms[r].max_xz);
    float best = INFINITY;
    RoomGoal g;
    g.room = int(r);
    for (int j = 0; j < grid.height(); ++j)
      for (int i = 0; i < grid.width(); ++i) {
        if (!grid.navigable_cell(i, j) || grid.island_of_cell(i, j) != island) continue;
        const Eigen::Vector3f p = grid.cell_center(i, j);
        if (!inside(rooms[r], {p.x(), p.z()}, c.room_margin)) continue;
        const float d = (Eigen::Vector2f(p.x(), p.z()) - centre).squaredNorm();
        if (d < best) best = d, g.target = p;
      }
    if (std::isfinite(best)) goals.push_back(std::move(g));
  }

  LavnTrajectory t;
  t.env_name = sim::scene_id_for(scene_spec);
  t.start_location = s.position;
  t.directory = dir;
  std::filesystem::create_directories(dir);
  DemonstrationSummary sum;
  sum.rooms = int(goals.size());
  sim::AgentConfig body;
  RoomGoal* target = nullptr;
  std::normal_distribution<float> jitter(0.0f, c.click_jitter_px);
  std::mt19937_64 noise_rng(seed ^ 0x9e3779b97f4a7c15ULL);  // its own stream: noise 0 leaves the routes as they were
  std::mt19937_64 driver_rng(seed ^ 0xd1b54a32d192ed03ULL);  // who drives each frame (DAgger), likewise its own
  sim::RgbdFrame obs;
  int stuck = 0;
  int learner_spins = 0;    // the learner's turns on the spot in a row (DAgger takeover)
  bool taken_over = false;  // the demonstrator drives until the agent moves forward

  // A learner's click in the grid's no-action cell records a frame without an action: frames are capped too.
  while (int(t.actions.size()) < c.max_actions && int(t.frames.size()) < 2 * c.max_actions) {
    const Eigen::Vector2f here(s.position.x(), s.position.z());
    std::vector<int> entered;
    for (auto& g : goals)
      if (!g.visited && inside(rooms[std::size_t(g.room)], here, c.room_margin) &&
          (here - Eigen::Vector2f(g.target.x(), g.target.z())).norm() <= c.visit_radius)
        g.visited = true, entered.push_back(g.room);
    if (target && target->visited) target = nullptr;
    if (!target) {
      // The nearest room not yet visited, by walking distance.
      const sim::GeodesicField from_here(grid, s.position);
      float best = INFINITY;
      for (auto& g : goals) {
        if (g.visited) continue;
        const float d = from_here.distance(g.target);
        if (d < best) best = d, target = &g;
      }
      if (!target) break;  // every reachable room visited: the whole space is explored
      if (!target->field) target->field = std::make_unique<sim::GeodesicField>(grid, target->target);
    }

    renderer.render(sim::Pose{s.position, s.yaw}, obs);
    LavnFrame f;
    f.id = int(t.frames.size()) + 1;
    f.location = s.position;
    f.orientation = s.yaw;
    write_frame_images(dir, f, W, H, obs.rgb.data(), obs.depth.data(), c.jpeg_quality);
    for (int r : entered) {
      // Right click on the room: its centre at about table height, where a person would point.
      const Eigen::Vector2f mid = 0.5f * (rooms[std::size_t(r)].min_xz + rooms[std::size_t(r)].max_xz);
      Eigen::Vector2f px;
      if (renderer.project(sim::Pose{s.position, s.yaw}, {mid.x(), s.position.y() + 1.0f, mid.y()}, px) && px.x() >= 0 &&
          px.x() < W && px.y() >= 0 && px.y() < H)
        t.landmarks.push_back({px.x(), px.y(), f.id});
    }

    Eigen::Vector2f aim = sim::aim_point(*target->field, s.position, c.lookahead);
    if ((aim - here).norm() < 1e-3f) {
      const Eigen::Vector2f d = target->field->descent_direction(s.position);
      aim = here + (d.squaredNorm() > 0.5f ? d : Eigen::Vector2f(-std::sin(s.yaw), -std::cos(s.yaw)));
    }
    const Eigen::Vector2f to = aim - here;
    const float err = sim::wrap_angle(std::atan2(-to.x(), -to.y()) - s.yaw);
    const std::string& goal_type = rooms[std::size_t(target->room)].type;
    const int here_room = room_at(rooms, here), aim_room = room_at(rooms, aim);
    float cx, cy;
    if (std::abs(err) > c.turn_in_place_deg * kPi / 180.0f || stuck >= 2) {
      // The way on is behind: the lower left or right cell turns on the spot.
      const bool left = stuck >= 2 ? (f.id / 4) % 2 == 0 : err > 0;
      cx = left ? 0.2f * W : 0.8f * W;
      cy = 0.9f * H;
      f.reason = stuck >= 2 ? "turn away from the obstacle" : "turn toward the " + goal_type;
    } else {
      const float reach = std::max(to.norm(), c.min_click_distance);
      const Eigen::Vector2f p = here + to.normalized() * reach;
      Eigen::Vector2f px;
      if (!renderer.project(sim::Pose{s.position, s.yaw}, {p.x(), s.position.y(), p.y()}, px)) px = {0.5f * W, 0.7f * H};
      cx = std::clamp(px.x(), 1.0f, W - 2.0f);
      cy = std::clamp(px.y(), 0.45f * H, 0.78f * H);
      if (aim_room >= 0 && aim_room != here_room) f.reason = "doorway into the " + rooms[std::size_t(aim_room)].type;
      else if (target->room == here_room) f.reason = "into the " + goal_type;
      else if (to.norm() < 0.8f * c.lookahead && target->field->distance({aim.x(), s.position.y(), aim.y()}) > 0.3f)
        f.reason = "around an obstacle toward the " + goal_type;
      else f.reason = "end of the hallway toward the " + goal_type;
    }
    const float jx = cx + jitter(rng), jy = cy + jitter(rng);
    if (jx >= 0 && jx < W && jy >= 0 && jy < H && same_cell(cx, cy, jx, jy, W, H)) cx = jx, cy = jy;
    f.click_x = cx;
    f.click_y = cy;
    t.frames.push_back(f);

    std::vector<std::uint8_t> executed = agent::grid_actions(cx, cy, W, H);
    bool learner_drove = false;
    if (learner) {
      // The learner sees every frame (its map and stack grow with each); its click is executed unless the expert drives.
      const auto [lx, ly] = learner(obs);
      // The draw is made every frame, so a takeover leaves later frames' drivers as they were.
      const bool learner_drives = std::uniform_real_distribution<double>(0, 1)(driver_rng) >= c.expert_share;
      if (c.takeover_after_spins > 0 && learner_spins >= c.takeover_after_spins) {
        if (!taken_over) ++sum.takeovers;
        taken_over = true;
      }
      if (learner_drives && !taken_over) {
        executed = agent::grid_actions(std::clamp(lx, 0.0f, W - 1.0f), std::clamp(ly, 0.0f, H - 1.0f), W, H);
        ++sum.learner_frames;
        learner_drove = true;
      }
    }
    if (c.action_noise > 0 && std::uniform_real_distribution<double>(0, 1)(noise_rng) < c.action_noise) {
      const int clicked = agent::grid_choice(cx, cy, W, H);
      int other = std::uniform_int_distribution<int>(0, clicked >= 0 ? 3 : 4)(noise_rng);  // another cell
      if (other >= clicked && clicked >= 0) ++other;
      executed = agent::choice_actions(other);
    }
    bool moved = false;
    for (std::uint8_t code : executed) {
      if (int(t.actions.size()) >= c.max_actions) break;
      const auto a = static_cast<sim::Action>(code);
      const sim::StepResult r = sim::step(grid, s, a, body);
      s = r.state;
      sum.path_length += r.distance_moved;
      moved |= a == sim::Action::move_forward && r.distance_moved > 0.05f;
      t.actions.emplace_back(sim::action_name(a));
    }
    const bool wanted_forward = std::find(executed.begin(), executed.end(), agent::kForward) != executed.end();
    // A learner's frame that left the agent where it was (turned on the spot, or
    // walked into a wall) counts toward a takeover; walking again ends one.
    if (learner_drove) learner_spins = moved ? 0 : learner_spins + 1;
    if (moved) learner_spins = 0, taken_over = false;
    stuck = wanted_forward && !moved ? stuck + 1 : (stuck >= 2 ? stuck - 1 : 0);
  }
  write_worker_graph(t, dir);
  sum.frames = int(t.frames.size());
  sum.actions = int(t.actions.size());
  for (const auto& g : goals) sum.rooms_visited += g.visited;
  return sum;
}

}  // namespace fn::learning
