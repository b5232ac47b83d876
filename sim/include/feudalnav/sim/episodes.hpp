// Image-goal test episodes following the NRNS protocol (docs/sim-navigation.md), and the
// NRNS / Habitat episode file format `{path_type}_{difficulty}.json.gz`.
//
// Protocol, per path: a start on an island of radius >= 1.5 m with a random
// yaw; a goal point on the same floor (|dy| <= 0.35 m) at geodesic distance in
// [1.5, 10] m; the greedy follower walks start -> goal until it is within 0.05 m
// (geodesic) and paths of 500 moves or more are dropped; the goal pose is the
// follower's final pose. Each path gives two episodes: from the start, and from
// the pose after the follower's first 10 actions. Each episode is then
// classified on its own, with 3-D euclidean distances as NRNS computes them:
//   straight if geodesic / euclidean < 1.2 and the start-goal heading
//   difference is within the heading threshold, else curved;
//   difficulty easy / medium / hard by distance.
// The paper's text and the NRNS code differ (docs/sim-navigation.md); both are here as
// ProtocolVariant, and the default is the paper:
//   Paper: heading difference < 45 deg; difficulty by euclidean distance,
//          [1.5, 3), [3, 5), [5, 10) m (episodes outside are dropped).
//   Code:  heading difference <= 35 deg; difficulty by geodesic distance,
//          < 3, [3, 5), >= 5 m; and, as NRNS's generate_test_instances.py
//          does: the second episode starts at the pose before the follower's
//          10th action (after 9), is kept only when straight, and the goal
//          pose is the pose before the follower's last move.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/navigation.hpp"

namespace fn::sim {

enum class ProtocolVariant : std::uint8_t { Paper, Code };
enum class PathType : std::uint8_t { Straight = 0, Curved = 1 };
enum class Difficulty : std::uint8_t { Easy = 0, Medium = 1, Hard = 2 };

struct Category {
  PathType path_type = PathType::Straight;
  Difficulty difficulty = Difficulty::Easy;
  /// "straight_easy", ... (the file stem of the category's episode file).
  std::string name() const;
  /// 0..5 in the order straight easy/medium/hard, curved easy/medium/hard.
  int index() const { return static_cast<int>(path_type) * 3 + static_cast<int>(difficulty); }
  static Category from_index(int i);
  bool operator==(const Category& o) const { return path_type == o.path_type && difficulty == o.difficulty; }
};
const char* path_type_name(PathType t);   ///< "straight" / "curved"
const char* difficulty_name(Difficulty d);  ///< "easy" / "medium" / "hard"
/// All six categories in index order.
std::array<Category, 6> all_categories();

struct EpisodeProtocol {
  ProtocolVariant variant = ProtocolVariant::Paper;
  float min_island_radius = 1.5f;
  float max_height_difference = 0.35f;
  float min_geodesic = 1.5f, max_geodesic = 10.0f;
  int max_follower_actions = 500;     ///< paths whose follower needs this many moves (stop not counted) or more are dropped
  int second_episode_offset = 10;     ///< the second episode starts after this many follower actions (code: 9)
  /// Keep the second episode only when it is straight (NRNS code: yes; the paper: no).
  bool second_episode_straight_only = false;
  /// Drop a second episode that starts where the first does (the follower's first
  /// `second_episode_offset` actions were all turns): it repeats the first's start and
  /// goal with another heading. The protocol keeps them (about 9 % of episodes).
  bool drop_repeated_starts = false;
  /// Goal pose = the follower's pose before its last move (NRNS code) instead of its final pose.
  bool goal_pose_before_last_action = false;
  float straight_ratio = 1.2f;        ///< geodesic / euclidean below this may be straight
  float straight_heading_deg = 45.0f; ///< paper: < 45; code: <= 35
  float easy_below = 3.0f, medium_below = 5.0f;
  /// The follower that makes the goal pose. NRNS runs habitat-lab's ShortestPathFollower with
  /// success_distance 0.05 m (geodesic, strict); the paper gives no value, so both variants use it.
  FollowerConfig follower = [] {
    FollowerConfig f;
    f.goal_radius = 0.05f;
    return f;
  }();

  static EpisodeProtocol paper();
  static EpisodeProtocol code();
  /// "paper" or "code"; throws std::invalid_argument otherwise.
  static EpisodeProtocol from_name(const std::string& name);
  /// The category of an episode, or nullopt when it falls outside every category.
  std::optional<Category> classify(float geodesic, float euclidean, float heading_difference_rad) const;
};

struct Episode {
  std::string episode_id;
  std::string scene_id;  ///< like NRNS: "<dataset dir>/<Name>.glb"
  Eigen::Vector3f start_position{0, 0, 0};
  Eigen::Vector4f start_rotation{0, 0, 0, 1};  ///< [x, y, z, w]
  Eigen::Vector3f goal_position{0, 0, 0};
  Eigen::Vector4f goal_rotation{0, 0, 0, 1};   ///< [x, y, z, w]
  float length_shortest = 0.0f;                ///< geodesic start-goal, metres
  // Extras written under "info" (absent in NRNS files; then NaN / nullopt).
  float euclidean_distance = std::numeric_limits<float>::quiet_NaN();
  float heading_difference_deg = std::numeric_limits<float>::quiet_NaN();
  int follower_actions = -1;  ///< follower moves from this start to the goal pose, plus its stop
  std::optional<Category> category;
};

/// Thrown by the episode reader; what() names the file (and episode id when known).
struct EpisodeFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// scene_id for a generated scene spec: "gen:test/3" -> "data/scene_datasets/feudalnav/test_3.glb"
/// (the file name `feudalnav gen-scenes` exports it as); any other spec is returned unchanged.
std::string scene_id_for(const std::string& scene_spec);
/// Inverse of scene_id_for for generated houses; other ids unchanged.
std::string scene_spec_for(const std::string& scene_id);
/// True when two scene ids name the same scene: equal ids, or paths to the same
/// file however they are spelt (./a.glb, dir/../a.glb, an absolute path).
bool same_scene(const std::string& a, const std::string& b);

struct GenerationStats {
  std::size_t paths_tried = 0, paths_followed = 0, paths_dropped_long = 0;
  std::size_t paths_not_reached = 0;  ///< the follower gave up before the goal radius (dropped too)
  std::array<std::size_t, 6> per_category{};
};

/// Generates episodes on one scene. Deterministic for a given grid, protocol and seed.
class EpisodeGenerator {
 public:
  EpisodeGenerator(const NavGrid& grid, EpisodeProtocol protocol, std::string scene_id, std::uint64_t seed);

  /// Produces up to quota[c] episodes for each category c (index order), trying
  /// at most max_paths start/goal paths. `progress` (may be empty) is called after each kept path.
  std::vector<Episode> generate(const std::array<int, 6>& quota, std::size_t max_paths,
                                const std::function<void(const GenerationStats&)>& progress = {});
  const GenerationStats& stats() const { return stats_; }

 private:
  const NavGrid* grid_;
  EpisodeProtocol protocol_;
  std::string scene_id_;
  std::uint64_t seed_;
  GenerationStats stats_;
};

/// An episode set on disk is a directory of one file per category, as NRNS
/// ships them: `DIR/<category name>.json.gz` (e.g. DIR/straight_easy.json.gz).
std::string category_episode_file(const std::string& dir, const Category& category);

/// Writes `{"episodes": [...]}` as gzip JSON. Throws std::runtime_error naming the file.
void write_episodes(const std::string& path, const std::vector<Episode>& episodes);
/// Reads and validates an NRNS-style episode file; throws EpisodeFormatError naming
/// the file (not gzip, truncated, bad JSON, missing fields, NaN/inf or wrong-length vectors).
std::vector<Episode> read_episodes(const std::string& path);
/// The same from bytes already in memory; `name` is used in error messages.
std::vector<Episode> parse_episodes(const std::string& bytes, const std::string& name);

}  // namespace fn::sim
