// Keypoint matching with geometric verification: the one matcher behind the
// goal matcher, the worker's waypoint re-localisation, matcher calibration
// and (later) the training clusters. A KeypointMatcher is not shared between
// threads: each actor owns one.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fn::vision {

enum class Detector { Orb, Akaze, Sift };
/// "orb", "akaze" or "sift"; throws std::invalid_argument naming the choices.
Detector parse_detector(const std::string& name);

/// Which model RANSAC verifies the tentative matches against.
enum class Geometry {
  Fundamental,  ///< two views of a 3-D scene (goal image vs observation); needs >= 8 matches
  Homography,   ///< a small patch seen again (a crop around a waypoint); needs >= 4 matches
};

struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  bool empty() const { return keypoints.empty(); }
};

/// The verified matches of query features in a train image.
struct MatchResult {
  int tentative = 0;                ///< matches that passed the ratio test
  int inliers = 0;                  ///< of those, consistent with one RANSAC model
  std::vector<cv::Point2f> points;  ///< inlier keypoints in the *train* image
  std::vector<cv::Point2f> query_points;  ///< their matches in the *query* image, index for index
  cv::Point2f mean{0, 0};           ///< their mean (valid when inliers > 0)
};

class KeypointMatcher {
 public:
  /// `max_features` caps keypoints per image; `ratio` is Lowe's ratio test;
  /// `fast_threshold` is ORB's FAST corner threshold (OpenCV's default 20;
  /// lower finds corners of fainter contrast, such as plain walls' edges).
  KeypointMatcher(Detector detector, int max_features, double ratio, int fast_threshold = 20);
  ~KeypointMatcher();
  KeypointMatcher(KeypointMatcher&&) noexcept;
  KeypointMatcher& operator=(KeypointMatcher&&) noexcept;

  /// Keypoints and descriptors of an 8-bit image (gray or RGB), inside `mask` if given.
  Features detect(const cv::Mat& image, const cv::Mat& mask = cv::Mat()) const;
  /// Matches `query` into `train` and verifies them with RANSAC. With
  /// `min_inliers` > 0, RANSAC is skipped (inliers = 0) when fewer tentative
  /// matches than that passed the ratio test: a caller that only wants
  /// results above a threshold saves the cost.
  MatchResult match(const Features& query, const Features& train, Geometry geometry, int min_inliers = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The goal matcher's confidence for `inliers` verified matches:
/// inliers / (inliers + half), i.e. 0.5 at `half` inliers (docs/AGENT.md).
inline float match_confidence(int inliers, double half) {
  return inliers <= 0 ? 0.0f : float(inliers / (inliers + half));
}

}  // namespace fn::vision
