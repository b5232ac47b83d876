// Each rule of the agent on crafted inputs: the worker's grid, the goal
// override, the memory proxy map (clustering by alpha, disc radii, colours,
// Isomap, layout alignment), keypoint re-finding of a waypoint crop and the
// matcher's confidence on rendered views.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "agent/goal_override.hpp"
#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "vision/goal_position.hpp"
#include "feudalnav/actors/vision/keypoints.hpp"
#include "feudalnav/actors/vision/view_similarity.hpp"
#include "agent_test_support.hpp"
#include "feudalnav/sim/agent.hpp"
#include <opencv2/core.hpp>
#include <map>
#include <array>

namespace {

using namespace fn::agent;
using Actions = std::vector<std::uint8_t>;

TEST(WorkerGrid, EachCellGivesThePapersActions) {
  const int w = 640, h = 480;
  EXPECT_EQ(grid_actions(100, 100, w, h), (Actions{kTurnLeft, kForward}));   // top left
  EXPECT_EQ(grid_actions(320, 100, w, h), (Actions{kForward}));              // top middle
  EXPECT_EQ(grid_actions(600, 100, w, h), (Actions{kTurnRight, kForward}));  // top right
  EXPECT_EQ(grid_actions(100, 450, w, h), (Actions{kTurnLeft}));             // bottom left
  EXPECT_EQ(grid_actions(320, 450, w, h), (Actions{}));                      // bottom middle: none
  EXPECT_EQ(grid_actions(600, 450, w, h), (Actions{kTurnRight}));            // bottom right
}

TEST(WorkerGrid, LinesSitAtFortyAndSixtyPercentOfTheWidthAndEightyOfTheHeight) {
  const int w = 640, h = 480;
  EXPECT_EQ(grid_actions(255.9f, 10, w, h), (Actions{kTurnLeft, kForward}));
  EXPECT_EQ(grid_actions(256.0f, 10, w, h), (Actions{kForward}));
  EXPECT_EQ(grid_actions(383.9f, 10, w, h), (Actions{kForward}));
  EXPECT_EQ(grid_actions(384.0f, 10, w, h), (Actions{kTurnRight, kForward}));
  EXPECT_EQ(grid_actions(320, 383.9f, w, h), (Actions{kForward}));
  EXPECT_EQ(grid_actions(320, 384.0f, w, h), (Actions{}));
  EXPECT_EQ(grid_actions(-50, 900, w, h), (Actions{kTurnLeft}));  // outside: nearest cell
}

TEST(GoalOverride, OnlyAFreshSeenMatchReplacesTheWaypoint) {
  fn_GoalMatch m{};
  m.stamp.tick = 7;
  m.seen = true;
  m.inliers = 40;
  m.x = 12;
  m.y = 34;
  fn_Waypoint w{};
  w.x = 1;
  EXPECT_FALSE(goal_override(&m, 8, w));  // stale
  m.seen = false;
  EXPECT_FALSE(goal_override(&m, 7, w));  // not seen
  EXPECT_FALSE(goal_override(nullptr, 7, w));
  EXPECT_EQ(w.x, 1);
  m.seen = true;
  ASSERT_TRUE(goal_override(&m, 7, w));
  EXPECT_EQ(w.x, 12);
  EXPECT_EQ(w.y, 34);
  EXPECT_EQ(w.source, 1);
  // A located goal: the pixel aimed at its position, not the keypoints' mean (what it looks at).
  m.located = true;
  m.aim_x = 500;
  m.aim_y = 240;
  ASSERT_TRUE(goal_override(&m, 7, w));
  EXPECT_EQ(w.x, 500);
  EXPECT_EQ(w.y, 240);
}

TEST(GoalOverride, ASteerConfidenceAlsoHeadsForAGlimpsedGoal) {
  fn_GoalMatch m{};
  m.stamp.tick = 7;
  m.seen = false;  // below beta
  m.confidence = 0.32f;
  m.inliers = 12;
  m.x = 300;
  m.y = 200;
  fn_Waypoint w{};
  EXPECT_FALSE(goal_override(&m, 7, w));        // off by default
  EXPECT_FALSE(goal_override(&m, 7, w, 0.4));   // not confident enough
  ASSERT_TRUE(goal_override(&m, 7, w, 0.3));
  EXPECT_EQ(w.x, 300);
  EXPECT_EQ(w.y, 200);
  EXPECT_EQ(w.source, 1);
  m.inliers = 0;
  EXPECT_FALSE(goal_override(&m, 7, w, 0.3));   // nothing matched: no pixel to head for
  m.inliers = 12;
  EXPECT_FALSE(goal_override(&m, 8, w, 0.3));   // stale
}

Eigen::VectorXf feature(std::initializer_list<float> v) {
  Eigen::VectorXf f(long(v.size()));
  int i = 0;
  for (float x : v) f(i++) = x;
  return f;
}

TEST(MemoryProxyMap, FeaturesJoinTheNearestClusterOnlyBelowAlpha) {
  MpmConfig c;
  c.alpha = 300;
  MemoryProxyMap mpm(c);
  EXPECT_EQ(mpm.add(feature({0, 0, 0, 0})), 0);
  EXPECT_EQ(mpm.add(feature({20, 20, 20, 20})), 1);  // MSE 400 >= alpha: a new cluster
  EXPECT_EQ(mpm.add(feature({17, 17, 17, 17})), 1);  // MSE 289 to cluster 0 but 9 to cluster 1: the nearest
  EXPECT_FLOAT_EQ(mpm.clusters()[1].centre(0), 18.5f);  // centres are running means
  EXPECT_EQ(mpm.add(feature({1, 1, 1, 1})), 0);
  ASSERT_EQ(mpm.clusters().size(), 2u);
  EXPECT_EQ(mpm.clusters()[0].count, 2);
  EXPECT_EQ(mpm.clusters()[1].count, 2);
  c.alpha = 1000;  // a coarser alpha merges what a finer one separates
  MemoryProxyMap coarse(c);
  coarse.add(feature({0, 0, 0, 0}));
  EXPECT_EQ(coarse.add(feature({20, 20, 20, 20})), 0);
}

TEST(MemoryProxyMap, DiscRadiiGrowWithTheSquareRootOfTheCountUpToTheCap) {
  MpmConfig c;
  c.radius_min = 2, c.radius_per_sqrt_count = 1, c.radius_max = 12;
  MemoryProxyMap mpm(c);
  EXPECT_DOUBLE_EQ(mpm.radius(1), 3.0);
  EXPECT_DOUBLE_EQ(mpm.radius(4), 4.0);
  EXPECT_DOUBLE_EQ(mpm.radius(100), 12.0);
  EXPECT_LT(mpm.radius(9), mpm.radius(16));
}

TEST(MemoryProxyMap, EveryClusterHasItsOwnColour) {
  std::set<std::array<int, 3>> seen;
  for (int i = 0; i < 360; ++i) {
    std::uint8_t rgb[3];
    cluster_colour(i, rgb);
    EXPECT_GT(int(rgb[0]) + rgb[1] + rgb[2], 0) << "cluster " << i << " would vanish on the black map";
    seen.insert({rgb[0], rgb[1], rgb[2]});
  }
  EXPECT_EQ(seen.size(), 360u);
}

TEST(MemoryProxyMap, TheMapShowsOneDiscPerClusterInItsColourSizedByItsCount) {
  MpmConfig c;
  c.alpha = 1;
  MemoryProxyMap mpm(c);
  mpm.add(feature({0, 0}));
  for (int i = 0; i < 9; ++i) mpm.add(feature({100, 0}));
  const std::vector<std::uint8_t> img = mpm.draw();
  ASSERT_EQ(img.size(), std::size_t(c.map_width * c.map_height * 3));
  std::map<std::array<int, 3>, int> area;
  for (std::size_t p = 0; p < img.size(); p += 3) ++area[{img[p], img[p + 1], img[p + 2]}];
  std::uint8_t c0[3], c1[3];
  cluster_colour(0, c0);
  cluster_colour(1, c1);
  const int a0 = area[{c0[0], c0[1], c0[2]}], a1 = area[{c1[0], c1[1], c1[2]}];
  EXPECT_NEAR(a0, M_PI * 3 * 3, 12);  // radius 2 + sqrt(1)
  EXPECT_NEAR(a1, M_PI * 5 * 5, 20);  // radius 2 + sqrt(9)
  EXPECT_EQ(area.size(), 3u);         // black, and the two discs
}

TEST(Isomap, UnrollsPointsAlongACurveInOrder) {
  // A spiral arc in 3-D: Isomap's first coordinate follows arc length.
  const int n = 30;
  Eigen::MatrixXd p(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 0.2 * i;
    p.row(i) << std::cos(t) * (1 + t), std::sin(t) * (1 + t), 0.1 * t;
  }
  const Eigen::MatrixX2d y = isomap_2d(p, 2);
  const double sign = y(n - 1, 0) > y(0, 0) ? 1 : -1;
  for (int i = 1; i < n; ++i) EXPECT_GT(sign * (y(i, 0) - y(i - 1, 0)), 0) << "point " << i << " out of order";
  // Geodesic length is preserved: the end-to-end spread equals the arc's length.
  double arc = 0;
  for (int i = 1; i < n; ++i) arc += (p.row(i) - p.row(i - 1)).norm();
  EXPECT_NEAR(std::abs(y(n - 1, 0) - y(0, 0)), arc, 0.05 * arc);
}

TEST(Isomap, AlignmentUndoesRotationReflectionScaleAndShift) {
  Eigen::MatrixX2d prev(4, 2);
  prev << 0, 0, 1, 0, 1, 2, -1, 3;
  Eigen::Matrix2d r;
  const double a = 0.7;
  r << std::cos(a), std::sin(a), -std::sin(a), std::cos(a);
  Eigen::Matrix2d mirror = Eigen::Matrix2d::Identity();
  mirror(0, 0) = -1;
  Eigen::MatrixX2d next(5, 2);
  next.topRows(4) = ((prev * mirror * r * 2.5).rowwise() + Eigen::RowVector2d(4, -3));
  next.row(4) = (Eigen::RowVector2d(2, 2) * mirror * r * 2.5) + Eigen::RowVector2d(4, -3);  // a new cluster
  const Eigen::MatrixX2d aligned = align_to(next, prev);
  EXPECT_LT((aligned.topRows(4) - prev).norm(), 1e-9);
  EXPECT_LT((aligned.row(4) - Eigen::RowVector2d(2, 2)).norm(), 1e-9);
}

TEST(Isomap, TheLayoutStaysPutAsClustersAreAdded) {
  MpmConfig c;
  c.alpha = 1;
  MemoryProxyMap mpm(c);
  for (int i = 0; i < 6; ++i) mpm.add(feature({float(10 * i), float(3 * (i % 2)), 0}));
  const Eigen::MatrixX2d before = mpm.layout();
  mpm.add(feature({60, 3, 0}));
  const Eigen::MatrixX2d after = mpm.layout();
  const double spread = (before.rowwise() - before.colwise().mean()).norm();
  EXPECT_LT((after.topRows(6) - before).norm(), 0.1 * spread);
}

// Rendered views of a generated house at a test episode's start, for the keypoint rules.
struct HouseViews {
  static constexpr int kW = 320, kH = 240;
  /// `spec`: test house 0, or the same house in another appearance (gen:test-plain/0).
  explicit HouseViews(const char* spec = "gen:test/0")
      : scene(std::make_shared<const fn::sim::RayScene>(fn::sim::load_scene(spec))) {}
  std::shared_ptr<const fn::sim::RayScene> scene;
  fn::sim::CameraConfig camera = [] {
    fn::sim::CameraConfig c;
    c.width = kW;
    c.height = kH;
    return c;
  }();
  fn::sim::Renderer renderer{scene, camera};
  fn::sim::Pose start = [] {
    const auto ep = fn::sim::read_episodes(fn::test::episode_file()).front();
    return fn::sim::Pose{ep.start_position, fn::sim::quaternion_to_yaw(ep.start_rotation)};
  }();
  cv::Mat view(const fn::sim::Pose& p, std::vector<float>* depth = nullptr) const {
    const auto o = renderer.render(p);
    if (depth) *depth = o.depth;
    return cv::Mat(kH, kW, CV_8UC3, const_cast<std::uint8_t*>(o.rgb.data())).clone();
  }
  /// The world point seen at pixel (x, y) of pose p, from its z-depth.
  Eigen::Vector3f unproject(const fn::sim::Pose& p, float x, float y, float z) const {
    const float f = 0.5f * kW / std::tan(0.5f * camera.hfov_deg * float(M_PI) / 180.0f);
    const Eigen::Vector3f cam((x - 0.5f * kW) / f * z, -(y - 0.5f * kH) / f * z, -z);
    const float c = std::cos(p.yaw), s = std::sin(p.yaw);
    return p.position + Eigen::Vector3f(0, camera.sensor_height, 0) +
           Eigen::Vector3f(c * cam.x() + s * cam.z(), cam.y(), -s * cam.x() + c * cam.z());
  }
};

TEST(KeypointMatching, ACropAroundAWaypointIsFoundAgainAfterAStepForward) {
  HouseViews h;
  fn::sim::Pose b = h.start;
  b.position += Eigen::Vector3f(-std::sin(b.yaw), 0, -std::cos(b.yaw)) * 0.25f;  // Habitat: forward is -Z
  fn::vision::KeypointMatcher m(fn::vision::Detector::Orb, 500, 0.8);
  std::vector<float> depth;
  const cv::Mat first = h.view(h.start, &depth), second = h.view(b);
  // The waypoint: the first view's strongest keypoint near the centre, as a person clicks on something.
  const fn::vision::Features all = m.detect(first);
  cv::Point2f wp(-1, -1);
  for (const auto& k : all.keypoints)
    if (std::abs(k.pt.x - 160) < 80 && std::abs(k.pt.y - 120) < 60 && depth[std::size_t(k.pt.y) * 320 + std::size_t(k.pt.x)] > 1.0f) {
      wp = k.pt;
      break;
    }
  ASSERT_GE(wp.x, 0) << "no textured point near the centre of the test view";
  cv::Mat mask = cv::Mat::zeros(first.rows, first.cols, CV_8U);
  mask(cv::Rect(int(wp.x) - 40, int(wp.y) - 40, 81, 81) & cv::Rect(0, 0, first.cols, first.rows)).setTo(255);
  const fn::vision::Features crop = m.detect(first, mask);
  const auto r = m.match(crop, m.detect(second), fn::vision::Geometry::Homography);
  ASSERT_GE(r.inliers, 6);
  // Where the crop's keypoints truly are in the second view: project their 3-D points.
  std::vector<Eigen::Vector2f> truth;
  for (const auto& k : crop.keypoints) {
    const float z = depth[std::size_t(k.pt.y) * 320 + std::size_t(k.pt.x)];
    Eigen::Vector2f px, back;
    ASSERT_TRUE(h.renderer.project(h.start, h.unproject(h.start, k.pt.x, k.pt.y, z), back));
    ASSERT_LT((back - Eigen::Vector2f(k.pt.x, k.pt.y)).norm(), 1.5f) << "the test's unprojection is wrong";
    if (h.renderer.project(b, h.unproject(h.start, k.pt.x, k.pt.y, z), px)) truth.push_back(px);
  }
  // Each re-found point lies where some crop keypoint truly went.
  int right = 0;
  for (const auto& p : r.points) {
    float nearest = 1e9f;
    for (const auto& t : truth) nearest = std::min(nearest, (t - Eigen::Vector2f(p.x, p.y)).norm());
    right += nearest < 4.0f;
  }
  EXPECT_GE(right, int(0.8 * r.inliers)) << right << " of " << r.inliers << " re-found points are where the crop went";
}

TEST(KeypointMatching, TheGoalMatchersConfidenceIsHighForTheGoalViewAndLowFacingAway) {
  HouseViews h;
  for (auto d : {fn::vision::Detector::Orb, fn::vision::Detector::Akaze, fn::vision::Detector::Sift}) {
    fn::vision::KeypointMatcher m(d, 1000, 0.8);
    const cv::Mat goal = h.view(h.start);
    fn::sim::Pose away = h.start;
    away.yaw += float(M_PI);
    fn::sim::Pose near = h.start;
    near.yaw += 0.26f;  // one 15-degree turn
    const auto g = m.detect(goal);
    const float same = fn::vision::match_confidence(m.match(g, m.detect(goal), fn::vision::Geometry::Fundamental).inliers, 25);
    const float turned = fn::vision::match_confidence(m.match(g, m.detect(h.view(near)), fn::vision::Geometry::Fundamental).inliers, 25);
    const float behind = fn::vision::match_confidence(m.match(g, m.detect(h.view(away)), fn::vision::Geometry::Fundamental).inliers, 25);
    EXPECT_GT(same, 0.6f) << "detector " << int(d);
    EXPECT_GT(turned, behind) << "detector " << int(d);
    EXPECT_LT(behind, 0.5f) << "detector " << int(d);
  }
}

TEST(ViewSimilarity, OnPlainWallsTheGoalViewIsLikeAViewNearItAndUnlikeTheViewsAway) {
  // The plain appearance, where keypoints fail: flat colours, only the layout left.
  const HouseViews h("gen:test-plain/0");
  const fn::vision::ViewSimilarityConfig c;
  const auto goal = fn::vision::describe_view(h.view(h.start), c);
  fn::sim::Pose turned = h.start, behind = h.start, side = h.start;
  turned.yaw += 0.13f;  // half a 15-degree turn
  behind.yaw += float(M_PI);
  side.yaw += float(M_PI) / 2;
  const double same = fn::vision::view_similarity(goal, goal, c.max_shift);
  const double near = fn::vision::view_similarity(goal, fn::vision::describe_view(h.view(turned), c), c.max_shift);
  const double away = fn::vision::view_similarity(goal, fn::vision::describe_view(h.view(behind), c), c.max_shift);
  const double aside = fn::vision::view_similarity(goal, fn::vision::describe_view(h.view(side), c), c.max_shift);
  EXPECT_NEAR(same, 1.0, 1e-6);
  EXPECT_GT(near, 0.8) << "half a turn from the goal view";
  EXPECT_LT(away, near - 0.3) << "the view behind";
  EXPECT_LT(aside, near - 0.3) << "the view to the side";
  // A flat image carries nothing to compare: no similarity, no exception.
  const auto flat = fn::vision::describe_view(cv::Mat(h.kH, h.kW, CV_8UC3, cv::Scalar(90, 90, 90)), c);
  EXPECT_EQ(fn::vision::view_similarity(goal, flat, c.max_shift), -1.0);
  EXPECT_THROW(fn::vision::describe_view(cv::Mat(), c), std::invalid_argument);
}

TEST(KeypointMatching, ALowerFastThresholdFindsMoreOfAPlainGoalAndMatchesItBetter) {
  const HouseViews h("gen:test-plain/0");
  fn::sim::Pose turned = h.start;
  turned.yaw += 0.13f;
  const cv::Mat goal = h.view(h.start), near = h.view(turned);
  const fn::vision::KeypointMatcher standard(fn::vision::Detector::Orb, 1000, 0.8), faint(fn::vision::Detector::Orb, 1000, 0.8, 4);
  const auto g20 = standard.detect(goal), g4 = faint.detect(goal);
  EXPECT_GT(g4.keypoints.size(), g20.keypoints.size() + 20) << "FAST 4 against 20 on a plain view";
  const int inliers20 = standard.match(g20, standard.detect(near), fn::vision::Geometry::Fundamental).inliers;
  const int inliers4 = faint.match(g4, faint.detect(near), fn::vision::Geometry::Fundamental).inliers;
  EXPECT_GT(inliers4, inliers20) << "verified matches half a turn from the goal view";
}

TEST(GoalPosition, PnPFromTheMatchesFindsWhereTheGoalViewWasTaken) {
  HouseViews h;
  fn::vision::KeypointMatcher m(fn::vision::Detector::Orb, 1000, 0.8);
  // The goal view looks down the deepest direction from the episode's start, as NRNS goal views
  // look along a path.
  fn::sim::Pose goal = h.start;
  float deepest = 0;
  for (int k = 0; k < 24; ++k) {
    fn::sim::Pose p = h.start;
    p.yaw += float(k) * float(M_PI) / 12;
    std::vector<float> d;
    h.view(p, &d);
    const float centre = d[std::size_t(h.kH / 2) * h.kW + h.kW / 2];
    if (std::isfinite(centre) && centre > deepest) deepest = centre, goal = p;
  }
  ASSERT_GT(deepest, 2.0f) << "no open view from the test start";
  const cv::Mat goal_image = h.view(goal);
  const auto camera = fn::vision::Pinhole::from_hfov(h.kW, h.kH, h.camera.hfov_deg);
  // The agent stands ahead of the goal pose (so it sees part of what the goal image shows), off to
  // one side, turned: the goal camera is behind it.
  for (const auto& [ahead, left, turn] : std::vector<std::array<float, 3>>{{0.5f, 0.0f, 0.0f}, {0.5f, 0.25f, 0.17f}}) {
    fn::sim::Pose obs = goal;
    const Eigen::Vector3f fwd(-std::sin(goal.yaw), 0, -std::cos(goal.yaw)), right(std::cos(goal.yaw), 0, -std::sin(goal.yaw));
    obs.position += fwd * ahead - right * left;
    obs.yaw += turn;
    std::vector<float> depth;
    const cv::Mat view = h.view(obs, &depth);
    const cv::Mat z(h.kH, h.kW, CV_32FC1, depth.data());
    const auto r = m.match(m.detect(goal_image), m.detect(view), fn::vision::Geometry::Fundamental);
    ASSERT_GE(r.inliers, 20) << "too few matches to test the estimate";
    const auto g = fn::vision::estimate_goal_position(r.points, r.query_points, z, camera, 12);
    ASSERT_TRUE(g.has_value());
    // The truth in the agent's frame.
    const Eigen::Vector3f delta = goal.position - obs.position;
    const Eigen::Vector3f of(-std::sin(obs.yaw), 0, -std::cos(obs.yaw)), orr(std::cos(obs.yaw), 0, -std::sin(obs.yaw));
    EXPECT_NEAR(g->forward, delta.dot(of), 0.12) << "case ahead " << ahead << " left " << left;
    EXPECT_NEAR(g->right, delta.dot(orr), 0.12) << "case ahead " << ahead << " left " << left;
  }
  // Matches whose pairs are shuffled agree on no pose.
  const auto r = m.match(m.detect(goal_image), m.detect(goal_image), fn::vision::Geometry::Fundamental);
  std::vector<float> depth;
  h.view(goal, &depth);
  const cv::Mat z(h.kH, h.kW, CV_32FC1, depth.data());
  std::vector<cv::Point2f> shuffled = r.query_points;
  std::reverse(shuffled.begin(), shuffled.end());
  EXPECT_FALSE(fn::vision::estimate_goal_position(r.points, shuffled, z, camera, 12).has_value());
  // The goal view itself: the goal is where the agent stands.
  const auto here = fn::vision::estimate_goal_position(r.points, r.query_points, z, camera, 12);
  ASSERT_TRUE(here.has_value());
  EXPECT_LT(here->distance(), 0.05);
}

}  // namespace
