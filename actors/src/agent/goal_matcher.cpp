// GoalMatcher: keypoint matching of every observation against the episode's
// goal image (the paper uses SuperGlue; we use OpenCV features
// with RANSAC verification). Publishes a confidence in [0, 1], whether the
// goal is seen (confidence > beta), the verified matches' mean pixel and the
// depth there, which the mid-level manager's goal override and the worker's
// stop rule use. With `locate`, it also estimates where the goal camera stands
// (vision/goal_position.hpp) once the goal is seen, and the pixel to steer for
// toward it. With `view_cue`, a second cue that needs no keypoints: when the
// goal image has at most `view_max_goal_keypoints` keypoints (a goal the
// matcher can hardly see, such as a plain wall), the whole-view similarity of
// the observation to the goal image (feudalnav/actors/vision/view_similarity.hpp) above
// `view_threshold` for `view_ticks` ticks in a row says the goal is here
// (docs/AGENT.md, "The second goal cue"). An agent actor: RGB, depth and the
// goal image only.
#include <algorithm>
#include <opencv2/core.hpp>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/actors/vision/cv_image.hpp"
#include "vision/goal_position.hpp"
#include "feudalnav/actors/vision/keypoints.hpp"
#include "feudalnav/actors/vision/view_similarity.hpp"

namespace fn::actors {
namespace {

class GoalMatcher : public Actor {
 public:
  Param<std::string> detector{this, "detector", "orb", "keypoint detector/descriptor",
                               OneOf{{"orb", "akaze", "sift"}}};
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

  Param<int> sparse_fast_threshold{this, "sparse_fast_threshold", 0,
                                   "ORB FAST threshold for goals with at most sparse_goal_keypoints keypoints, for the "
                                   "goal and every observation of the episode (0 = OpenCV's 20 always)",
                                   Range{0, 100}};
  Param<int> sparse_goal_keypoints{this, "sparse_goal_keypoints", 300,
                                   "a goal image with at most this many keypoints is sparse", Range{0, 1000000}};
  Param<bool> view_cue{this, "view_cue", false,
                       "second goal cue: whole-view similarity to the goal image, for goals with few keypoints"};
  // 0.7: the lowest threshold whose precision is at least 0.9 on train houses (calibrate-matcher --random-views).
  Param<double> view_threshold{this, "view_threshold", 0.7, "view similarity above which the goal is here",
                               Range{-1, 1}};
  Param<int> view_max_goal_keypoints{this, "view_max_goal_keypoints", 300,
                                     "the view cue is used when the goal image has at most this many keypoints",
                                     Range{0, 1000000}};
  Param<int> view_ticks{this, "view_ticks", 2, "ticks in a row the view similarity must stay above the threshold",
                        Range{1, 100}};
  Param<bool> view_peak{this, "view_peak", false,
                        "say the goal is here one tick after the similarity peaks (above the threshold) instead of "
                        "as soon as it is above"};

  Input<fn_Image> rgb{this, "rgb"};
  Input<fn_Image> depth{this, "depth"};
  Input<fn_Image> goal{this, "goal"};
  Output<fn_GoalMatch> match{this, "match"};

  bool is_agent() const override { return true; }

  void configure(Resources&) override {
    matcher_ = std::make_unique<vision::KeypointMatcher>(vision::parse_detector(*detector), *max_features, *ratio);
    if (*sparse_fast_threshold > 0) {
      if (*detector != "orb") throw std::runtime_error(name() + ": sparse_fast_threshold is for the orb detector");
      sparse_matcher_ = std::make_unique<vision::KeypointMatcher>(vision::Detector::Orb, *max_features, *ratio,
                                                                  *sparse_fast_threshold);
    }
  }
  void reset(const EpisodeInfo&) override {
    described_goal_ = nullptr;
    view_run_ = 0;
    view_previous_ = -1;
  }

  void fire(FireContext& ctx) override {
    const auto g = goal.latest();
    const auto obs = rgb.latest();
    const auto d = depth.latest();
    if (!g || !obs || !d) throw std::runtime_error(name() + ": needs rgb, depth and goal at the first tick");
    if (g.get() != described_goal_) {  // a new episode's goal: describe it once
      const cv::Mat goal_rgb = vision::rgb_view(*g, name() + ".goal");
      goal_features_ = matcher_->detect(goal_rgb);
      const int goal_keypoints = int(goal_features_.keypoints.size());  // with the default detector
      // A sparse goal (a plain wall): this episode detects with the lower FAST threshold, goal and views alike.
      episode_matcher_ = matcher_.get();
      const bool sparse = goal_keypoints <= *sparse_goal_keypoints;
      if (sparse_matcher_ && sparse) {
        episode_matcher_ = sparse_matcher_.get();
        goal_features_ = episode_matcher_->detect(goal_rgb);
      }
      use_view_ = *view_cue && goal_keypoints <= *view_max_goal_keypoints;
      if (use_view_) goal_view_ = vision::describe_view(goal_rgb, view_config_);
      described_goal_ = g.get();
      // In the episode's result: how visible the goal is to keypoints, and whether the view cue is in use.
      ctx.report("goal_keypoints", double(goal_keypoints));
      if (sparse_matcher_) ctx.report("sparse_goal", sparse ? 1.0 : 0.0);
      if (*view_cue) ctx.report("view_cue", use_view_ ? 1.0 : 0.0);
    }
    const vision::Features here = episode_matcher_->detect(vision::rgb_view(*obs, name() + ".rgb"));
    const vision::MatchResult r = episode_matcher_->match(goal_features_, here, vision::Geometry::Fundamental);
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
    if (use_view_) {
      const double similarity =
          vision::view_similarity(goal_view_, vision::describe_view(vision::rgb_view(*obs, name() + ".rgb"), view_config_),
                                  view_config_.max_shift);
      out->view_similarity = float(std::clamp(similarity, -1.0, 1.0));
      const int run = similarity > *view_threshold ? view_run_ + 1 : 0;
      // At the peak: the view was above the threshold long enough and is now getting less like the goal's.
      out->view_near = *view_peak ? view_run_ >= *view_ticks && similarity < view_previous_ : run >= *view_ticks;
      view_run_ = run;
      view_previous_ = similarity;
    }
    match.write(out);
  }

 private:
  // Where the aim pixel goes (fractions of the image). Toward the goal's bearing, at mid height,
  // while the bearing lies within kAimEdge of the centre; else low in the bottom corner cell on
  // the goal's side, which the worker's grid (worker_grid.hpp: lines at 0.4 W, 0.6 W, 0.8 H)
  // turns into a turn on the spot toward it.
  static constexpr double kAimEdge = 0.45;
  static constexpr float kAimMidHeight = 0.5f, kCornerLeft = 0.2f, kCornerRight = 0.8f, kCornerHeight = 0.9f;

  void locate_goal(const vision::MatchResult& r, const cv::Mat& z, fn_GoalMatch& out) const {
    const auto camera = vision::Pinhole::from_hfov(z.cols, z.rows, *hfov_deg);
    const auto g = vision::estimate_goal_position(r.points, r.query_points, z, camera, *min_pose_inliers);
    if (!g) return;
    out.located = true;
    out.goal_forward = float(g->forward);
    out.goal_right = float(g->right);
    const double edge = kAimEdge * double(z.cols);  // keep the aim inside the image, off its border
    const double u = g->forward > 0 ? camera.focal * g->right / g->forward : 0.0;
    if (g->forward > 0 && std::abs(u) <= edge) {
      out.aim_x = float(camera.cx + u);
      out.aim_y = kAimMidHeight * float(z.rows);
    } else {
      out.aim_x = (g->right < 0 ? kCornerLeft : kCornerRight) * float(z.cols);
      out.aim_y = kCornerHeight * float(z.rows);
    }
  }

  std::unique_ptr<vision::KeypointMatcher> matcher_;
  std::unique_ptr<vision::KeypointMatcher> sparse_matcher_;  ///< with sparse_fast_threshold, when set
  vision::KeypointMatcher* episode_matcher_ = nullptr;       ///< the one this episode's goal chose
  vision::Features goal_features_;
  const vision::ViewSimilarityConfig view_config_{};
  bool use_view_ = false;
  vision::ViewDescriptor goal_view_;
  int view_run_ = 0;
  double view_previous_ = -1;
  const void* described_goal_ = nullptr;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::GoalMatcher, "GoalMatcher",
                         "agent: keypoint match of the observation against the goal image (confidence, pixel, depth)");
