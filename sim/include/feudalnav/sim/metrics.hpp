// Image-goal navigation metrics, as the paper and the NRNS code measure them:
// success = the agent called stop within `success_distance` (Euclidean) of the
// goal position before the action limit; SPL = S * l / max(l, p) with l the
// shortest geodesic start-goal length and p the path the agent travelled.
// Aggregation per category (straight/curved x easy/medium/hard) with averages
// in the paper's table layout (Succ / SPL in %).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "feudalnav/sim/episodes.hpp"

namespace fn::sim {

struct MetricsConfig {
  float success_distance = 1.0f;  ///< metres, Euclidean
  int max_actions = 500;          ///< stop must be called within this many actions (stop included)
};

/// What happened in one episode.
struct EpisodeRun {
  std::string episode_id;
  Category category;
  std::vector<Eigen::Vector3f> positions;  ///< agent positions, [0] = start, one per action after it
  bool called_stop = false;                ///< the agent's own last action was stop
  int num_actions = 0;                     ///< actions taken, stop included
  Eigen::Vector3f goal_position{0, 0, 0};
  float shortest_length = 0.0f;            ///< geodesic start-goal (the episode's length_shortest)
};

struct EpisodeMetrics {
  bool success = false;
  float spl = 0.0f;
  float distance_to_goal = 0.0f;  ///< Euclidean, final position
  float path_length = 0.0f;       ///< metres travelled
  float shortest_length = 0.0f;
  int num_actions = 0;
};

/// Sum of the segment lengths of a polyline.
float path_length(const std::vector<Eigen::Vector3f>& positions);
/// The scoring rules on an episode's outcome, its trajectory already reduced
/// to its length and final distance (what a judge sees): the one definition of
/// success and SPL, which compute_metrics uses too. SPL is 1 for a success on
/// an episode of zero shortest length.
EpisodeMetrics score_episode(bool called_stop, int num_actions, float distance_to_goal, float path_length,
                             float shortest_length, const MetricsConfig& config = {});
EpisodeMetrics compute_metrics(const EpisodeRun& run, const MetricsConfig& config = {});

/// Per-category and averaged results.
class MetricsTable {
 public:
  void add(const Category& c, const EpisodeMetrics& m);

  struct Cell {
    std::size_t episodes = 0;
    double success = 0, spl = 0, distance_to_goal = 0, path_length = 0;  ///< means (success, spl in [0, 1])
  };
  Cell category(const Category& c) const;
  /// Average over the path type's three difficulties (the paper's "avg"
  /// column: mean of the category means, over categories that have episodes).
  Cell average(PathType t) const;
  /// Over every episode.
  Cell overall() const;

  /// The paper's layout: one row `label`, columns Straight Easy / Medium / Hard /
  /// Avg then Curved Easy / Medium / Hard / Avg, each "Succ / SPL" in %.
  std::string markdown(const std::string& label) const;
  /// One line per category plus averages: category,episodes,success,spl,distance_to_goal,path_length.
  std::string csv() const;

 private:
  std::array<std::vector<EpisodeMetrics>, 6> per_;
};

}  // namespace fn::sim
