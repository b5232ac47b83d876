// GoalMatcher: keypoint matching of every observation against the episode's
// goal image (the paper uses SuperGlue; we use OpenCV features
// with RANSAC verification). Publishes a confidence in [0, 1], whether the
// goal is seen (confidence > beta), the verified matches' mean pixel and the
// depth there, which the mid-level manager's goal override and the worker's
// stop rule use. With `locate`, it also estimates where the goal camera stands
// (vision/goal_position.hpp) once the goal is seen, and the pixel to steer for
// toward it. An agent actor: RGB, depth and the goal image only.
#include <opencv2/core.hpp>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"
#include "vision/cv_image.hpp"
#include "vision/goal_position.hpp"
#include "vision/keypoints.hpp"

namespace fn::actors {
namespace {

class GoalMatcher : public Actor {
 public:
  Param<std::string> detector{this, "detector", "orb", "keypoint detector/descriptor: orb, akaze or sift"};
  Param<int> max_features{this, "max_features", 1000, "keypoints per image", Range{16, 20000}};
  Param<double> ratio{this, "ratio", 0.8, "Lowe's ratio test", Range{0.1, 1.0}};
  Param<double> half_inliers{this, "half_inliers", 25, "verified matches that give confidence 0.5", Range{1, 1000}};
  Param<double> beta{this, "beta", 0.7, "confidence above which the goal counts as seen", Range{0, 1}};
  Param<int> depth_window{this, "depth_window", 4, "half-size (px) of the window whose median depth is reported",
                          Range{0, 64}};
  Param<bool> locate{this, "locate", false,
                     "estimate the goal camera's position by PnP once the goal is seen (off = the paper's matcher)"};
  Param<double> hfov_deg{this, "hfov_deg", 120, "the camera's horizontal field of view, degrees", Range{10, 170}};
  Param<int> min_pose_inliers{this, "min_pose_inliers", 12, "PnP inliers needed to report a position",
                              Range{6, 1000}};

  Input<fn_Image> rgb{this, "rgb"};
  Input<fn_Image> depth{this, "depth"};
  Input<fn_Image> goal{this, "goal"};
  Output<fn_GoalMatch> match{this, "match"};

  bool is_agent() const override { return true; }

  void configure(Resources&) override {
    matcher_ = std::make_unique<vision::KeypointMatcher>(vision::parse_detector(*detector), *max_features, *ratio);
  }
  void reset(const EpisodeInfo&) override { described_goal_ = nullptr; }

  void fire(FireContext&) override {
    const auto g = goal.latest();
    const auto obs = rgb.latest();
    const auto d = depth.latest();
    if (!g || !obs || !d) throw std::runtime_error(name() + ": needs rgb, depth and goal at the first tick");
    if (g.get() != described_goal_) {  // a new episode's goal: describe it once
      goal_features_ = matcher_->detect(vision::rgb_view(*g, name() + ".goal"));
      described_goal_ = g.get();
    }
    const vision::Features here = matcher_->detect(vision::rgb_view(*obs, name() + ".rgb"));
    const vision::MatchResult r = matcher_->match(goal_features_, here, vision::Geometry::Fundamental);
    auto out = match.make();
    out->inliers = std::uint32_t(r.inliers);
    out->confidence = vision::match_confidence(r.inliers, *half_inliers);
    out->seen = out->confidence > *beta;
    if (r.inliers > 0) {
      out->x = r.mean.x;
      out->y = r.mean.y;
      const cv::Mat z = vision::depth_view(*d, name() + ".depth");
      out->depth = vision::depth_at(z, r.mean.x, r.mean.y, *depth_window);
      if (*locate && out->seen) locate_goal(r, z, *out);
    }
    match.write(out);
  }

 private:
  // The aim pixel: toward the goal's bearing in the top row when it is within
  // the view (minus a margin), else the bottom corner cell on its side.
  void locate_goal(const vision::MatchResult& r, const cv::Mat& z, fn_GoalMatch& out) const {
    const auto camera = vision::Pinhole::from_hfov(z.cols, z.rows, *hfov_deg);
    const auto g = vision::estimate_goal_position(r.points, r.query_points, z, camera, *min_pose_inliers);
    if (!g) return;
    out.located = true;
    out.goal_forward = float(g->forward);
    out.goal_right = float(g->right);
    const double edge = 0.45 * double(z.cols);  // keep the aim inside the image, off its border
    const double u = g->forward > 0 ? camera.focal * g->right / g->forward : 0.0;
    if (g->forward > 0 && std::abs(u) <= edge) {
      out.aim_x = float(camera.cx + u);
      out.aim_y = 0.5f * float(z.rows);
    } else {
      out.aim_x = (g->right < 0 ? 0.2f : 0.8f) * float(z.cols);
      out.aim_y = 0.9f * float(z.rows);
    }
  }

  std::unique_ptr<vision::KeypointMatcher> matcher_;
  vision::Features goal_features_;
  const void* described_goal_ = nullptr;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::GoalMatcher, "GoalMatcher",
                         "agent: keypoint match of the observation against the goal image (confidence, pixel, depth)");
