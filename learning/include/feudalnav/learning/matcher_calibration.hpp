// Calibration of the goal matcher's confidence (the paper's
// SuperGlue confidence and beta = 0.7 do not carry over to our matcher). On
// episodes of the train houses, every pose of the shortest path from start to
// goal is matched against the goal image; a pose is a positive when the goal
// is within `success_distance` (Euclidean, the success rule) and in view
// (heading within half the field of view of the goal image's). Sweeping the
// threshold gives precision and recall of "confidence > threshold" for that
// event; beta is the threshold of highest F1.
// The same views (and, with `random_views`, views from random places of the
// house, which the shortest path never shows) also give the curve of the
// second goal cue, the whole-view similarity (feudalnav/actors/vision/view_similarity.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "feudalnav/actors/vision/view_similarity.hpp"

namespace fn::calibration {

struct MatcherCalibrationConfig {
  std::string split = "train";
  int houses = 8;                 ///< first houses of the split
  int per_category = 2;           ///< NRNS episodes per category per house
  int width = 640, height = 480;  ///< the agent's camera
  double hfov = 120;
  std::string detector = "orb";
  int max_features = 1000;
  int fast_threshold = 20;        ///< ORB's FAST threshold (GoalMatcher.sparse_fast_threshold for sparse goals)
  double ratio = 0.8;
  double half_inliers = 25;       ///< the GoalMatcher's confidence scale
  double success_distance = 1.0;
  std::uint64_t seed = 1;
  int random_views = 0;           ///< views per episode from random navigable places and headings
  vision::ViewSimilarityConfig view;
};

struct Sample {
  float confidence;
  float distance;       ///< Euclidean to the goal, metres
  float depth;          ///< depth at the matched centre (0 = no match)
  bool positive;
  float view_similarity;  ///< the second cue (feudalnav/actors/vision/view_similarity.hpp)
  int goal_keypoints;     ///< keypoints the detector found on the goal image
  bool on_path;           ///< a view of the shortest path (else a random one)
};

struct CurvePoint {
  double threshold, precision, recall, f1;
};

struct MatcherCalibration {
  std::vector<Sample> samples;
  std::vector<CurvePoint> curve;  ///< thresholds 0.00, 0.01, ... 0.99
  CurvePoint best;                ///< highest F1
  int positives = 0;
};

/// Runs the calibration; `progress(done, total)` after each episode.
MatcherCalibration calibrate_matcher(const MatcherCalibrationConfig& config,
                                     const std::function<void(int, int)>& progress = {});

/// The curve of "confidence > threshold" over the shortest paths' views
/// (exposed for tests).
std::vector<CurvePoint> precision_recall(const std::vector<Sample>& samples);

/// The curve of "view_similarity > threshold" (thresholds 0.00 .. 0.99) over
/// the samples whose goal image has at most `max_goal_keypoints` keypoints.
std::vector<CurvePoint> view_precision_recall(const std::vector<Sample>& samples, int max_goal_keypoints);

}  // namespace fn::calibration
