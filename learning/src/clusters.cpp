#include "feudalnav/learning/clusters.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "cache_file.hpp"
#include "feudalnav/actors/vision/keypoints.hpp"

namespace fn::learning {

TrajectoryClusters cluster_trajectory(const LavnTrajectory& t, const ClusterConfig& c,
                                      const std::function<void(int, int)>& progress) {
  const vision::KeypointMatcher matcher(vision::parse_detector(c.detector), c.max_features, c.ratio);
  TrajectoryClusters out;
  out.psi = c.psi;
  out.detector = c.detector;
  std::vector<vision::Features> centres;
  // confidence > psi  <=>  inliers > psi * half / (1 - psi)
  const int join_inliers = c.psi >= 1 ? 1 << 30 : int(std::floor(c.psi * c.half_inliers / (1 - c.psi))) + 1;
  const int n = int(t.frames.size());
  for (int i = 0; i < n; ++i) {
    const LavnImages im = load_frame(t, std::size_t(i));
    const cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.rgb.data()));
    vision::Features f = matcher.detect(rgb);
    int best = -1, best_inliers = 0;
    float best_conf = 0;
    for (std::size_t k = 0; k < centres.size(); ++k) {
      // Only a match above psi and above the best so far matters: RANSAC runs only when it could be one.
      const auto r = matcher.match(centres[k], f, vision::Geometry::Fundamental, std::max(join_inliers, best_inliers + 1));
      const float conf = vision::match_confidence(r.inliers, c.half_inliers);
      if (conf > best_conf) best_conf = conf, best = int(k), best_inliers = r.inliers;
    }
    if (best >= 0 && best_conf > c.psi) {
      out.cluster_of_frame.push_back(best);
      out.confidence.push_back(best_conf);
    } else {
      out.cluster_of_frame.push_back(int(centres.size()));
      out.centre_frame.push_back(i);
      out.confidence.push_back(1.0f);
      centres.push_back(std::move(f));
    }
    if (progress) progress(i + 1, n);
  }
  return out;
}

TrajectoryClusters trajectory_clusters(const LavnTrajectory& t, const ClusterConfig& c,
                                       const std::function<void(int, int)>& progress) {
  const std::string file = (std::filesystem::path(t.directory) / "clusters.json").string();
  if (std::ifstream in(file); in) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
      TrajectoryClusters out;
      out.psi = j.at("psi").get<double>();
      out.detector = j.at("detector").get<std::string>();
      out.cluster_of_frame = j.at("cluster_of_frame").get<std::vector<int>>();
      out.centre_frame = j.at("centre_frame").get<std::vector<int>>();
      out.confidence = j.at("confidence").get<std::vector<float>>();
      if (std::abs(out.psi - c.psi) < 1e-9 && out.detector == c.detector) {
        if (out.cluster_of_frame.size() != t.frames.size())
          throw std::runtime_error(file + ": " + std::to_string(out.cluster_of_frame.size()) + " frames, the trajectory has " +
                                   std::to_string(t.frames.size()) + " (delete it to recompute)");
        if (out.confidence.size() != t.frames.size())
          throw std::runtime_error(file + ": " + std::to_string(out.confidence.size()) + " confidences for " +
                                   std::to_string(t.frames.size()) + " frames (delete it to recompute)");
        for (int k : out.cluster_of_frame)
          if (k < 0 || std::size_t(k) >= out.centre_frame.size())
            throw std::runtime_error(file + ": cluster index " + std::to_string(k) + " out of range (delete it to recompute)");
        // A centre is a frame of the trajectory, and the frame it names belongs to its own cluster.
        for (std::size_t k = 0; k < out.centre_frame.size(); ++k) {
          const int f = out.centre_frame[k];
          if (f < 0 || std::size_t(f) >= t.frames.size() || out.cluster_of_frame[std::size_t(f)] != int(k))
            throw std::runtime_error(file + ": cluster " + std::to_string(k) + "'s centre frame " + std::to_string(f) +
                                     " is not a frame of that cluster (delete it to recompute)");
        }
        if (progress) progress(int(t.frames.size()), int(t.frames.size()));
        return out;
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(file + ": corrupt (" + std::string(e.what()) + "); delete it to recompute");
    }
  }
  TrajectoryClusters out = cluster_trajectory(t, c, progress);
  const nlohmann::json j = {{"psi", out.psi},
                            {"detector", out.detector},
                            {"cluster_of_frame", out.cluster_of_frame},
                            {"centre_frame", out.centre_frame},
                            {"confidence", out.confidence}};
  write_cache_file(file, [&](std::ostream& o) { o << j.dump() << "\n"; });  // another training may write it too
  return out;
}

}  // namespace fn::learning
