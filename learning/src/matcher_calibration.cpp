#include "feudalnav/learning/matcher_calibration.hpp"

#include <cmath>
#include <random>
#include <opencv2/core.hpp>

#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/actors/vision/cv_image.hpp"
#include "feudalnav/actors/vision/keypoints.hpp"

namespace fn::calibration {

namespace {

template <class Score, class Counts>
std::vector<CurvePoint> sweep(const std::vector<Sample>& samples, Score score, Counts counts) {
  int positives = 0;
  for (const auto& s : samples) positives += counts(s) && s.positive;
  std::vector<CurvePoint> curve;
  for (int t = 0; t < 100; ++t) {
    const double th = t / 100.0;
    int tp = 0, fp = 0;
    for (const auto& s : samples)
      if (counts(s) && score(s) > th) (s.positive ? tp : fp)++;
    const double precision = tp + fp ? double(tp) / (tp + fp) : 1.0;
    const double recall = positives ? double(tp) / positives : 0.0;
    const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
    curve.push_back({th, precision, recall, f1});
  }
  return curve;
}

}  // namespace

std::vector<CurvePoint> precision_recall(const std::vector<Sample>& samples) {
  return sweep(samples, [](const Sample& s) { return s.confidence; }, [](const Sample& s) { return s.on_path; });
}

std::vector<CurvePoint> view_precision_recall(const std::vector<Sample>& samples, int max_goal_keypoints) {
  return sweep(samples, [](const Sample& s) { return s.view_similarity; },
               [max_goal_keypoints](const Sample& s) { return s.goal_keypoints <= max_goal_keypoints; });
}

MatcherCalibration calibrate_matcher(const MatcherCalibrationConfig& c, const std::function<void(int, int)>& progress) {
  MatcherCalibration out;
  const auto specs = sim::split_scene_specs(c.split);
  const int houses = std::min<int>(c.houses, int(specs.size()));
  vision::KeypointMatcher matcher(vision::parse_detector(c.detector), c.max_features, c.ratio, c.fast_threshold);
  sim::CameraConfig cam;
  cam.width = c.width, cam.height = c.height, cam.hfov_deg = float(c.hfov);
  const int total = houses * 6 * c.per_category;
  int done = 0;
  for (int h = 0; h < houses; ++h) {
    auto scene = std::make_shared<const sim::RayScene>(sim::load_scene(specs[std::size_t(h)]));
    const sim::NavGrid grid = sim::NavGrid::build(*scene);
    const sim::Renderer renderer(scene, cam);
    sim::EpisodeGenerator gen(grid, sim::EpisodeProtocol::paper(), sim::scene_id_for(specs[std::size_t(h)]),
                              c.seed + std::uint64_t(h));
    const auto episodes = gen.generate({c.per_category, c.per_category, c.per_category, c.per_category, c.per_category, c.per_category}, 4000);
    for (const auto& ep : episodes) {
      const float goal_yaw = sim::quaternion_to_yaw(ep.goal_rotation);
      const auto goal = renderer.render(sim::Pose{ep.goal_position, goal_yaw});
      const cv::Mat goal_rgb(c.height, c.width, CV_8UC3, const_cast<std::uint8_t*>(goal.rgb.data()));
      const vision::Features goal_features = matcher.detect(goal_rgb);
      const vision::ViewDescriptor goal_view = vision::describe_view(goal_rgb, c.view);
      const sim::GeodesicField field(grid, ep.goal_position);
      sim::AgentState s;
      s.position = ep.start_position;
      s.yaw = sim::quaternion_to_yaw(ep.start_rotation);
      const auto path = sim::follow_shortest_path(field, s);
      std::vector<sim::Pose> poses;
      for (const auto& pose : path.poses) poses.push_back(sim::Pose{pose.position, pose.yaw});
      const std::size_t path_views = poses.size();
      std::mt19937_64 rng(c.seed * 7919 + std::uint64_t(done));
      std::uniform_real_distribution<float> yaw(-float(M_PI), float(M_PI));
      for (int i = 0; i < c.random_views; ++i)
        if (const auto p = grid.sample_navigable(rng)) poses.push_back(sim::Pose{*p, yaw(rng)});
      for (std::size_t v = 0; v < poses.size(); ++v) {
        const sim::Pose& pose = poses[v];
        const auto o = renderer.render(pose);
        const cv::Mat rgb(c.height, c.width, CV_8UC3, const_cast<std::uint8_t*>(o.rgb.data()));
        const cv::Mat depth(c.height, c.width, CV_32FC1, const_cast<float*>(o.depth.data()));
        const auto r = matcher.match(goal_features, matcher.detect(rgb), vision::Geometry::Fundamental);
        Sample smp;
        smp.confidence = vision::match_confidence(r.inliers, c.half_inliers);
        smp.distance = (pose.position - ep.goal_position).norm();
        smp.depth = r.inliers > 0 ? vision::depth_at(depth, r.mean.x, r.mean.y, 4) : 0.0f;
        const float heading = std::abs(sim::wrap_angle(pose.yaw - goal_yaw));
        smp.positive = smp.distance <= c.success_distance && heading <= float(c.hfov / 2 * M_PI / 180);
        smp.view_similarity = float(vision::view_similarity(goal_view, vision::describe_view(rgb, c.view), c.view.max_shift));
        smp.goal_keypoints = int(goal_features.keypoints.size());
        smp.on_path = v < path_views;
        out.samples.push_back(smp);
      }
      if (progress) progress(++done, total);
    }
  }
  for (const auto& s : out.samples) out.positives += s.positive && s.on_path;
  out.curve = precision_recall(out.samples);
  out.best = out.curve.front();
  for (const auto& p : out.curve)
    if (p.f1 > out.best.f1) out.best = p;
  return out;
}

}  // namespace fn::calibration
