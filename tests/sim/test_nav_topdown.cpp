// Top-down maps and episode videos.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/topdown.hpp"
#include "feudalnav/sim/video.hpp"
#include "nav_test_scenes.hpp"

using namespace fn::sim;
using namespace fn::sim::test;
namespace fs = std::filesystem;

TEST(NavTopDown, MapShowsNavigableObstaclesAndOverlay) {
  Built b = build(split_room(true));
  TopDownOverlay o;
  o.has_start = o.has_goal = true;
  o.start = {1, 0, 1};
  o.goal = {5, 0, 1};
  o.trajectory = {{1, 0, 1}, {3, 0, 2}, {5, 0, 1}};
  const Image8 im = draw_topdown_map(b.grid, o, 20.0f);
  EXPECT_NEAR(im.width, b.grid.width() * b.grid.cell_size() * 20.0f, 1.0f);
  ASSERT_EQ(im.rgb.size(), static_cast<std::size_t>(im.width) * im.height * 3);
  auto px = [&](float x, float z) {
    const int i = static_cast<int>((x - b.grid.origin().x()) * 20), j = static_cast<int>((z - b.grid.origin().y()) * 20);
    const unsigned char* p = &im.rgb[(static_cast<std::size_t>(j) * im.width + i) * 3];
    return cv::Vec3b(p[0], p[1], p[2]);
  };
  EXPECT_EQ(px(2.0f, 3.0f), cv::Vec3b(222, 233, 245));  // navigable
  EXPECT_EQ(px(3.0f, 0.7f), cv::Vec3b(90, 90, 90));     // the dividing wall
  EXPECT_GT(px(5.0f, 1.0f)[0], 150);                    // the goal is red
  EXPECT_LT(px(5.0f, 1.0f)[2], 100);
  const std::string path = (fs::temp_directory_path() / "fn_topdown.png").string();
  write_png(path, im);
  const cv::Mat back = cv::imread(path);
  EXPECT_EQ(back.cols, im.width);
  fs::remove(path);
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", im), std::runtime_error);
}

TEST(NavTopDown, EpisodeVideoIsWritten) {
  Built b = build(l_corridor());
  const GeodesicField f(b.grid, Eigen::Vector3f(7.4f, 0, 3.0f));
  const auto path = follow_shortest_path(f, AgentState{{0.6f, 0, 0.6f}, 0.0f});
  ASSERT_TRUE(path.reached);
  const std::string out = (fs::temp_directory_path() / "fn_episode.mp4").string();
  {
    EpisodeVideoWriter v(out, b.grid, VideoConfig{10.0, 20.0f, 120});
    Image8 obs;
    obs.width = 160;
    obs.height = 120;
    obs.rgb.assign(160 * 120 * 3, 128);
    v.set_goal(f.goal(), &obs);
    for (const auto& p : path.poses) v.add_frame(obs, p);
    EXPECT_EQ(v.frames(), static_cast<int>(path.poses.size()));
  }
  ASSERT_TRUE(fs::exists(out));
  EXPECT_GT(fs::file_size(out), 1000u);
  fs::remove(out);
}
