// NRNS episode protocol: categories, thresholds and the generator.
#include "feudalnav/sim/episodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "feudalnav/sim/geodesic.hpp"

namespace fn::sim {

namespace {
constexpr float kPi = 3.14159265358979323846f;
}

const char* path_type_name(PathType t) { return t == PathType::Straight ? "straight" : "curved"; }

const char* difficulty_name(Difficulty d) {
  switch (d) {
    case Difficulty::Easy: return "easy";
    case Difficulty::Medium: return "medium";
    case Difficulty::Hard: return "hard";
  }
  return "unknown";
}

std::string Category::name() const { return std::string(path_type_name(path_type)) + "_" + difficulty_name(difficulty); }

Category Category::from_index(int i) {
  i = std::clamp(i, 0, 5);
  return Category{static_cast<PathType>(i / 3), static_cast<Difficulty>(i % 3)};
}

std::array<Category, 6> all_categories() {
  std::array<Category, 6> out;
  for (int i = 0; i < 6; ++i) out[static_cast<std::size_t>(i)] = Category::from_index(i);
  return out;
}

EpisodeProtocol EpisodeProtocol::paper() { return EpisodeProtocol{}; }

EpisodeProtocol EpisodeProtocol::code() {
  EpisodeProtocol p;
  p.variant = ProtocolVariant::Code;
  p.straight_heading_deg = 35.0f;
  // generate_test_instances.py records the pose *before* stepping, so "after 10 steps" is the
  // pose after 9, and the last recorded pose (the goal) is the one before the final move.
  p.second_episode_offset = 9;
  p.second_episode_straight_only = true;
  p.goal_pose_before_last_action = true;
  return p;
}

EpisodeProtocol EpisodeProtocol::from_name(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "code") return code();
  throw std::invalid_argument("unknown episode protocol '" + name + "' (expected paper or code)");
}

std::optional<Category> EpisodeProtocol::classify(float geodesic, float euclidean, float heading_rad) const {
  if (!std::isfinite(geodesic) || !std::isfinite(euclidean) || !std::isfinite(heading_rad)) return std::nullopt;
  if (geodesic < min_geodesic || geodesic > max_geodesic || !(euclidean > 0.0f)) return std::nullopt;
  const float heading_deg = std::abs(wrap_angle(heading_rad)) * 180.0f / kPi;
  // Turns are exact multiples of 15 deg, so differences land exactly on thresholds like 45 deg;
  // compare with a small tolerance so float rounding cannot flip "< 45" or "<= 35".
  constexpr float kTol = 1e-2f;
  const bool heading_ok = variant == ProtocolVariant::Code ? heading_deg <= straight_heading_deg + kTol
                                                           : heading_deg < straight_heading_deg - kTol;
  Category c;
  c.path_type = geodesic / euclidean < straight_ratio && heading_ok ? PathType::Straight : PathType::Curved;
  const float d = variant == ProtocolVariant::Code ? geodesic : euclidean;
  if (variant == ProtocolVariant::Paper && (d < min_geodesic || d >= max_geodesic)) return std::nullopt;
  c.difficulty = d < easy_below ? Difficulty::Easy : d < medium_below ? Difficulty::Medium : Difficulty::Hard;
  return c;
}

std::string scene_id_for(const std::string& spec) {
  if (spec.rfind("gen:", 0) != 0) return spec;
  const std::string rest = spec.substr(4);
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash == 0) return spec;
  const std::string split = rest.substr(0, slash), num = rest.substr(slash + 1);
  if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) return spec;
  return "data/scene_datasets/feudalnav/" + split + "_" + num + ".glb";
}

std::string scene_spec_for(const std::string& id) {
  const std::string prefix = "data/scene_datasets/feudalnav/";
  if (id.rfind(prefix, 0) != 0 || id.size() < prefix.size() + 4 || id.compare(id.size() - 4, 4, ".glb") != 0) return id;
  const std::string stem = id.substr(prefix.size(), id.size() - 4 - prefix.size());
  const auto us = stem.rfind('_');
  if (us == std::string::npos || us == 0 || stem.find('/') != std::string::npos) return id;
  const std::string split = stem.substr(0, us), num = stem.substr(us + 1);
  if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) return id;
  return "gen:" + split + "/" + num;
}

bool same_scene(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

EpisodeGenerator::EpisodeGenerator(const NavGrid& grid, EpisodeProtocol protocol, std::string scene_id,
                                   std::uint64_t seed)
    : grid_(&grid), protocol_(std::move(protocol)), scene_id_(std::move(scene_id)), seed_(seed) {}

std::vector<Episode> EpisodeGenerator::generate(const std::array<int, 6>& quota, std::size_t max_paths,
                                                const std::function<void(const GenerationStats&)>& progress) {
  const NavGrid& g = *grid_;
  const EpisodeProtocol& P = protocol_;
  std::mt19937_64 rng(seed_);
  std::uniform_real_distribution<float> yaw_dist(-kPi, kPi);
  std::vector<Episode> out;
  stats_ = GenerationStats{};
  auto open = [&](int c) { return stats_.per_category[static_cast<std::size_t>(c)] < static_cast<std::size_t>(std::max(0, quota[static_cast<std::size_t>(c)])); };
  auto any_open = [&] {
    for (int c = 0; c < 6; ++c)
      if (open(c)) return true;
    return false;
  };
  // Which categories could a start episode with these distances fall into (heading unknown yet)?
  auto could_fill = [&](float geo, float euc) {
    auto c = P.classify(geo, euc, 0.0f);
    if (!c) return false;
    const int d = static_cast<int>(c->difficulty);
    if (open(3 + d)) return true;  // curved is always possible
    return c->path_type == PathType::Straight && open(d);
  };
  std::vector<int> candidates;
  const int n = g.width() * g.height();
  while (stats_.paths_tried < max_paths && any_open()) {
    ++stats_.paths_tried;
    const auto start = g.sample_navigable(rng, P.min_island_radius);
    if (!start) break;
    const float start_yaw = yaw_dist(rng);
    const GeodesicField from_start(g, *start);
    candidates.clear();
    for (int k = 0; k < n; ++k) {
      const int i = k % g.width(), j = k / g.width();
      const float d = from_start.at(i, j);
      if (!(d >= P.min_geodesic && d <= P.max_geodesic)) continue;
      const Eigen::Vector3f c = g.cell_center(i, j);
      if (std::abs(c.y() - start->y()) > P.max_height_difference) continue;
      const float e = (c - *start).norm();  // NRNS: 3-D euclidean distance
      if (could_fill(d, e)) candidates.push_back(k);
    }
    if (candidates.empty()) continue;
    const int k = candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
    std::uniform_real_distribution<float> jitter(-0.5f, 0.5f);
    Eigen::Vector3f goal = g.cell_center(k % g.width(), k / g.width());
    goal.x() += jitter(rng) * g.cell_size();
    goal.z() += jitter(rng) * g.cell_size();

    const GeodesicField to_goal(g, goal);
    FollowerConfig fc = P.follower;
    fc.max_actions = P.max_follower_actions + 1;  // the moves NRNS allows, plus the stop
    const FollowerResult path = follow_shortest_path(to_goal, AgentState{*start, start_yaw}, fc);
    ++stats_.paths_followed;
    if (!path.reached) {
      ++stats_.paths_not_reached;
      continue;
    }
    const std::size_t moves = path.actions.size() - 1;  // poses[moves] is the final pose
    if (static_cast<int>(moves) >= P.max_follower_actions) {
      ++stats_.paths_dropped_long;
      continue;
    }
    if (moves == 0 || (P.goal_pose_before_last_action && moves < 2)) continue;
    const std::size_t goal_index = P.goal_pose_before_last_action ? moves - 1 : moves;
    const AgentState goal_pose = path.poses[goal_index];
    const GeodesicField to_final(g, goal_pose.position);
    bool kept = false;
    for (int which = 0; which < 2; ++which) {
      const std::size_t offset = which == 0 ? 0 : static_cast<std::size_t>(std::max(0, P.second_episode_offset));
      if (which == 1 && offset == 0) continue;
      if (offset >= goal_index) continue;
      const AgentState s = path.poses[offset];
      if (which == 1 && P.drop_repeated_starts && s.position == path.poses[0].position) continue;
      if (std::abs(goal_pose.position.y() - s.position.y()) > P.max_height_difference) continue;
      const float geo = to_final.distance(s.position);
      const float euc = (goal_pose.position - s.position).norm();
      const float dh = wrap_angle(goal_pose.yaw - s.yaw);
      const auto cat = P.classify(geo, euc, dh);
      if (!cat || !open(cat->index())) continue;
      if (which == 1 && P.second_episode_straight_only && cat->path_type != PathType::Straight) continue;
      Episode e;
      e.episode_id = std::to_string(out.size());
      e.scene_id = scene_id_;
      e.start_position = s.position;
      e.start_rotation = yaw_to_quaternion(s.yaw);
      e.goal_position = goal_pose.position;
      e.goal_rotation = yaw_to_quaternion(goal_pose.yaw);
      e.length_shortest = geo;
      e.euclidean_distance = euc;
      e.heading_difference_deg = std::abs(dh) * 180.0f / kPi;
      e.follower_actions = static_cast<int>(goal_index - offset) + 1;
      e.category = cat;
      ++stats_.per_category[static_cast<std::size_t>(cat->index())];
      out.push_back(std::move(e));
      kept = true;
    }
    if (kept && progress) progress(stats_);
  }
  return out;
}

}  // namespace fn::sim
