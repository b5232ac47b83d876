// Where the goal camera stands, seen from the agent: the goal image's
// verified keypoint matches, lifted to 3-D with the observation's depth, give
// the goal camera's pose by PnP (the goal image is a view from the goal
// position). An agent-side estimate: RGB-D and the goal image
// only, no ground truth, no odometry.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace fn::vision {

/// Pinhole intrinsics of the shared camera (observation and goal image).
struct Pinhole {
  double focal = 0;  ///< pixels
  double cx = 0, cy = 0;
  /// The renderer's camera: square pixels, `hfov_deg` across `width`.
  static Pinhole from_hfov(int width, int height, double hfov_deg);
};

/// The goal camera's position in the agent's camera frame, on the floor plane.
struct GoalPosition {
  double forward = 0;  ///< metres along the agent's view direction
  double right = 0;    ///< metres to the agent's right
  int inliers = 0;     ///< PnP inliers behind the estimate
  double distance() const;
  double bearing() const;  ///< radians, positive to the right, in (-pi, pi]
};

/// Estimates the goal position from matched pixels: `observation_points[i]`
/// (where `depth`, z-depth in metres, is read) matches `goal_points[i]`.
/// Returns nothing when fewer than `min_inliers` matches with depth agree on
/// one pose (PnP RANSAC, `max_error_px` reprojection error in the goal image),
/// or when those are fewer than `min_share` of them: a pose that most
/// verified matches disagree with is a coincidence.
std::optional<GoalPosition> estimate_goal_position(const std::vector<cv::Point2f>& observation_points,
                                                   const std::vector<cv::Point2f>& goal_points, const cv::Mat& depth,
                                                   const Pinhole& camera, int min_inliers, double min_share = 0.5,
                                                   double max_error_px = 8.0);

}  // namespace fn::vision
