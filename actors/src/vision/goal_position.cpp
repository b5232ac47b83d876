#include "goal_position.hpp"

#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>

#include "feudalnav/actors/vision/cv_image.hpp"

namespace fn::vision {

Pinhole Pinhole::from_hfov(int width, int height, double hfov_deg) {
  Pinhole p;
  p.focal = 0.5 * width / std::tan(0.5 * hfov_deg * CV_PI / 180.0);
  // Pixel i's ray passes through i + 0.5 (the renderer's), and OpenCV puts pixel centres at integers.
  p.cx = 0.5 * width - 0.5;
  p.cy = 0.5 * height - 0.5;
  return p;
}

double GoalPosition::distance() const { return std::hypot(forward, right); }
double GoalPosition::bearing() const { return std::atan2(right, forward); }

std::optional<GoalPosition> estimate_goal_position(const std::vector<cv::Point2f>& observation_points,
                                                   const std::vector<cv::Point2f>& goal_points, const cv::Mat& depth,
                                                   const Pinhole& camera, int min_inliers, double min_share,
                                                   double max_error_px) {
  if (observation_points.size() != goal_points.size() || camera.focal <= 0) return std::nullopt;
  // Camera frame: x right, y down, z forward (OpenCV's), from pixel + z-depth.
  std::vector<cv::Point3f> world;
  std::vector<cv::Point2f> image;
  // An observation keypoint that several goal keypoints matched is ambiguous: drop all of its pairs.
  std::map<std::pair<float, float>, int> uses;
  for (const auto& p : observation_points) ++uses[{p.x, p.y}];
  for (std::size_t i = 0; i < observation_points.size(); ++i) {
    const cv::Point2f& p = observation_points[i];
    if (uses[{p.x, p.y}] > 1) continue;
    const float z = depth_at(depth, p.x, p.y, 0);
    if (!(z > 0.05f) || !std::isfinite(z)) continue;  // a miss or a pixel touching the lens
    world.emplace_back(float((p.x - camera.cx) / camera.focal * z), float((p.y - camera.cy) / camera.focal * z), z);
    image.push_back(goal_points[i]);
  }
  if (int(world.size()) < std::max(6, min_inliers)) return std::nullopt;
  const cv::Matx33d k(camera.focal, 0, camera.cx, 0, camera.focal, camera.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  // OpenCV's RANSAC seeds its own generator per call: the same matches give the same pose on every thread.
  if (!cv::solvePnPRansac(world, image, k, cv::noArray(), rvec, tvec, false, 200, float(max_error_px), 0.99, inliers,
                          cv::SOLVEPNP_EPNP) ||
      int(inliers.size()) < min_inliers || double(inliers.size()) < min_share * double(world.size()))
    return std::nullopt;
  // Refine on the inliers only.
  std::vector<cv::Point3f> wi;
  std::vector<cv::Point2f> ii;
  for (int i : inliers) wi.push_back(world[std::size_t(i)]), ii.push_back(image[std::size_t(i)]);
  cv::solvePnPRefineLM(wi, ii, k, cv::noArray(), rvec, tvec);
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  const cv::Vec3d t(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  const cv::Vec3d centre = -(r.t() * t);  // the goal camera's centre in the agent's camera frame
  // The goal camera is at the agent's own height (same floor, same camera): anything else is a wrong pose.
  if (!std::isfinite(centre[0]) || !std::isfinite(centre[2]) || !(std::abs(centre[1]) < 0.3)) return std::nullopt;
  GoalPosition g;
  g.forward = centre[2];
  g.right = centre[0];
  g.inliers = int(inliers.size());
  return g;
}

}  // namespace fn::vision
