// How recognisable places are to a keypoint matcher: ORB inlier matches
// between two nearby views of one room against views from other rooms. The
// goal matcher of the agent lives on this margin.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fn::sim {

struct RecognisabilityOptions {
  int width = 640, height = 480;  ///< the paper's camera
  float hfov_deg = 120.0f;
  int anchors_per_room = 2;
  float min_baseline = 0.5f, max_baseline = 1.5f;  ///< same-room pair distance, metres
  float max_yaw_change_deg = 30.0f;                ///< same-room pair heading difference
  int other_views = 2;                             ///< different-room views per anchor
  int orb_features = 1000;
  float ratio = 0.75f;         ///< Lowe's ratio test
  float ransac_px = 3.0f;      ///< fundamental-matrix RANSAC threshold
  std::uint64_t seed = 1;
};

struct RecognisabilityReport {
  std::vector<int> same_room;       ///< inliers per same-room pair
  std::vector<int> different_room;  ///< inliers per different-room pair
  std::vector<int> same_room_matches, different_room_matches;  ///< ratio-test matches before RANSAC
  double same_matches_median = 0, different_matches_median = 0;
  int anchors = 0;
  int confused = 0;         ///< anchors whose best other-room view had strictly more inliers than their same-room view
  int tied_or_worse = 0;    ///< ... at least as many (includes 0 = 0 ties: nothing matched anywhere)
  int same_below_15 = 0;    ///< same-room pairs with fewer than 15 inliers (weak views: blank walls, big turns)
  double same_median = 0, different_median = 0;
  double ratio() const { return same_median / (different_median > 1.0 ? different_median : 1.0); }
  double confusion_rate() const { return anchors ? static_cast<double>(confused) / anchors : 0.0; }
  double tie_rate() const { return anchors ? static_cast<double>(tied_or_worse) / anchors : 0.0; }
};

/// Measures over the given scene specs (e.g. split_scene_specs("test")).
/// `progress` (optional) is called after each scene with (done, total).
RecognisabilityReport measure_recognisability(const std::vector<std::string>& specs,
                                              const RecognisabilityOptions& options = {},
                                              void (*progress)(int done, int total) = nullptr);

}  // namespace fn::sim
