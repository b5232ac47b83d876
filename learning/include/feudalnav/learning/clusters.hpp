// Training clusters (paper, "High-level manager"): along a trajectory, each
// observation is keypoint-matched against every cluster centre found so far;
// it joins the centre it matches with the highest confidence when that
// confidence exceeds psi, and otherwise becomes a new centre. The matcher is
// the goal matcher's (ORB, ratio test, fundamental-matrix RANSAC) and psi is
// on its calibrated confidence scale (docs/calibration). Observations of one
// cluster are the encoder's positive pairs.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "feudalnav/learning/lavn.hpp"

namespace fn::learning {

struct ClusterConfig {
  double psi = 0.71;            ///< join threshold on the matcher's confidence (= the calibrated beta)
  std::string detector = "orb";
  int max_features = 1000;      ///< the goal matcher's defaults
  double ratio = 0.8;
  double half_inliers = 25;     ///< the confidence scale: inliers / (inliers + half)
};

struct TrajectoryClusters {
  std::vector<int> cluster_of_frame;  ///< per frame (trajectory order)
  std::vector<int> centre_frame;      ///< per cluster: the frame index that founded it
  std::vector<float> confidence;      ///< per frame: the confidence it joined with (1 for a centre)
  double psi = 0;
  std::string detector;
};

/// Clusters one trajectory; `progress(done, total)` after each frame.
TrajectoryClusters cluster_trajectory(const LavnTrajectory& t, const ClusterConfig& config,
                                      const std::function<void(int, int)>& progress = {});

/// <traj>/clusters.json: read it when it exists and was made with the same
/// psi and detector, else compute and write it. Throws naming a corrupt file.
TrajectoryClusters trajectory_clusters(const LavnTrajectory& t, const ClusterConfig& config,
                                       const std::function<void(int, int)>& progress = {});

}  // namespace fn::learning
