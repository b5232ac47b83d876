// The learning pipeline's data path: the LAVN reader and writer (the
// published layout, corrupt and truncated files), the scripted demonstrator
// (rooms visited, clicks that are the recorded actions, determinism),
// keypoint clusters, frame sets against the agent's own input code, and the
// trainers (a seed fixes the result; a resumed run equals an uninterrupted one).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "feudalnav/actors/agent/net_input.hpp"
#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/nets/net.hpp"
#include "feudalnav/nets/train.hpp"
#include "feudalnav/sim/agent.hpp"
#include "feudalnav/learning/clusters.hpp"
#include "feudalnav/learning/dataset.hpp"
#include "feudalnav/learning/demonstrator.hpp"
#include "feudalnav/learning/evaluation.hpp"
#include "feudalnav/learning/lavn.hpp"

namespace fs = std::filesystem;
using namespace fn::learning;

namespace {

std::string temp_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/learning_" + std::to_string(getpid()) + "_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

DemonstratorConfig small_camera() {
  DemonstratorConfig c;
  c.width = 160, c.height = 120;
  c.click_jitter_px = 2.5f;  // scaled with the image
  return c;
}

/// One recorded trajectory on a small train house, made once per test binary.
const std::string& demo_dir() {
  static const std::string dir = [] {
    const std::string d = temp_dir("demo") + "/Virtual/FeudalNav/traj_train_003";
    demonstrate("gen:train/3", d, 7, small_camera());
    return d;
  }();
  return dir;
}

/// Writes a trajectory in the published set's exact layout: Virtual/Gibson
/// (or Virtual/Matterport), absolute image paths of the authors' machine,
/// 8-bit JPEG depth.
std::string write_published_sample(const std::string& root, int frames, const std::string& dataset = "Gibson") {
  const std::string dir = root + "/Virtual/" + dataset + "/traj_Copemish";
  fs::create_directories(dir);
  nlohmann::json j;
  for (int i = 1; i <= frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%05d", i);
    cv::Mat rgb(48, 64, CV_8UC3, cv::Scalar(10 * i, 100, 200));
    cv::Mat depth(48, 64, CV_8UC1, cv::Scalar(51 * (i % 5)));  // 51 / 255 * 10 m = 2 m steps
    cv::imwrite(dir + "/rgb_" + name + ".jpg", rgb);
    cv::imwrite(dir + "/depth_" + name + ".jpg", depth);
    j["node" + std::to_string(i)] = {{"img_path", "/datasets/lavn-authors/traj_Copemish/rgb_" + std::string(name) + ".jpg"},
                                     {"depth_path", "/datasets/lavn-authors/traj_Copemish/depth_" + std::string(name) + ".jpg"},
                                     {"location", {0.25 * i, 0.0, -1.0}},
                                     {"orientation", 0.1 * i},
                                     {"click_point", {32, 20}},
                                     {"reason", ""}};
  }
  j["start_location"] = {0.25, 0.0, -1.0};
  j["goal_location"] = nullptr;
  j["landmarks"] = {{{10, 12}, 2}};
  j["actions"] = {"move_forward", "turn_left", "move_forward"};
  j["env_name"] = "Copemish";
  std::ofstream(dir + "/worker_graph.json") << j.dump();
  return dir;
}

void expect_error(const std::string& dir, const std::string& fragment) {
  try {
    read_trajectory(dir);
    ADD_FAILURE() << "no error; expected one mentioning '" << fragment << "'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("worker_graph.json"), std::string::npos) << "names the file: " << e.what();
  }
}

}  // namespace

TEST(Lavn, ReadsThePublishedLayoutWithForeignAbsolutePathsAndJpegDepth) {
  const std::string root = temp_dir("published");
  const std::string dir = write_published_sample(root, 3);
  const auto found = find_trajectories(root);
  ASSERT_EQ(found.size(), 1u);
  const LavnTrajectory t = read_trajectory(found[0]);
  EXPECT_EQ(t.env_name, "Copemish");
  ASSERT_EQ(t.frames.size(), 3u);
  EXPECT_EQ(t.frames[2].id, 3);
  EXPECT_FLOAT_EQ(t.frames[1].location.x(), 0.5f);
  EXPECT_FALSE(t.goal_location.has_value());
  ASSERT_EQ(t.landmarks.size(), 1u);
  EXPECT_EQ(t.landmarks[0].frame, 2);
  EXPECT_EQ(t.actions.size(), 3u);
  const LavnImages im = load_frame(t, 1);
  EXPECT_EQ(im.width, 64);
  EXPECT_EQ(im.height, 48);
  EXPECT_NEAR(im.depth[0], 4.0f, 0.1f);  // 8-bit depth 102 of 255 = 4 m
}

TEST(Lavn, FindsGibsonAndMatterportTrajectoriesUnderOneRoot) {
  const std::string root = temp_dir("published-both");
  write_published_sample(root, 2, "Gibson");
  write_published_sample(root, 3, "Matterport");
  const auto found = find_trajectories(root);
  ASSERT_EQ(found.size(), 2u);
  std::vector<std::size_t> frames;
  for (const auto& d : found) frames.push_back(read_trajectory(d).frames.size());
  std::sort(frames.begin(), frames.end());
  EXPECT_EQ(frames, (std::vector<std::size_t>{2, 3}));
}

TEST(Lavn, WriterAndReaderAgree) {
  const std::string dir = temp_dir("roundtrip") + "/traj_x";
  LavnTrajectory t;
  t.env_name = "x";
  t.start_location = {1, 0, 2};
  t.goal_location = Eigen::Vector3f(3, 0, 4);
  std::vector<std::uint8_t> rgb(32 * 24 * 3, 90);
  std::vector<float> depth(32 * 24, 3.217f);
  for (int i = 1; i <= 2; ++i) {
    LavnFrame f;
    f.id = i, f.location = {float(i), 0, 0}, f.orientation = 0.5f, f.click_x = 5, f.click_y = 6, f.reason = "doorway";
    fs::create_directories(dir);
    write_frame_images(dir, f, 32, 24, rgb.data(), depth.data());
    t.frames.push_back(f);
  }
  t.landmarks.push_back({1, 2, 2});
  t.actions = {"turn_right", "move_forward"};
  write_worker_graph(t, dir);
  const LavnTrajectory r = read_trajectory(dir);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[1].reason, "doorway");
  ASSERT_TRUE(r.goal_location.has_value());
  EXPECT_FLOAT_EQ(r.goal_location->z(), 4.0f);
  EXPECT_NEAR(load_frame(r, 0).depth[7], 3.217f, 0.001f);  // 16-bit millimetres
}

TEST(Lavn, CorruptOrTruncatedTrajectoriesNameTheFileAndTheFault) {
  const std::string root = temp_dir("corrupt");
  const std::string dir = write_published_sample(root, 3);
  const std::string file = dir + "/worker_graph.json";
  std::string good;
  {
    std::ifstream in(file);
    good.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(file) << good.substr(0, good.size() / 2);  // truncated
  expect_error(dir, "not valid JSON");
  auto j = nlohmann::json::parse(good);
  j["node2"].erase("click_point");
  std::ofstream(file) << j.dump();
  expect_error(dir, "\"node2\" has no \"click_point\"");
  j = nlohmann::json::parse(good);
  j["node1"]["location"] = {1, 2};
  std::ofstream(file) << j.dump();
  expect_error(dir, "location must be an array of 3 numbers");
  j = nlohmann::json::parse(good);
  j["actions"] = {"jump"};
  std::ofstream(file) << j.dump();
  expect_error(dir, "not one of stop, move_forward");
  j = nlohmann::json::parse(good);
  j["landmarks"] = {{{1, 2}, 99}};
  std::ofstream(file) << j.dump();
  expect_error(dir, "landmark on frame 99");
  std::ofstream(file) << good;
  fs::remove(dir + "/rgb_00002.jpg");
  expect_error(dir, "rgb_00002.jpg is missing");
  // An image that is there but cut short fails when it is decoded, naming it.
  std::ofstream(dir + "/rgb_00002.jpg") << "\xff\xd8\xff";
  const LavnTrajectory t = read_trajectory(dir);
  try {
    load_frame(t, 1);
    ADD_FAILURE() << "a truncated JPEG decoded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rgb_00002.jpg"), std::string::npos) << e.what();
  }
}

TEST(Demonstrator, VisitsTheRoomsAndRecordsClicksThatAreItsActions) {
  const LavnTrajectory t = read_trajectory(demo_dir());
  ASSERT_GT(t.frames.size(), 10u);
  EXPECT_LE(t.actions.size(), 500u);
  EXPECT_FALSE(t.landmarks.empty()) << "a landmark per newly visited room";
  // Replaying the clicks through the worker grid gives the recorded actions, and
  // each next frame's pose is where those actions lead.
  std::size_t a = 0;
  for (std::size_t i = 0; i < t.frames.size(); ++i) {
    const auto& f = t.frames[i];
    ASSERT_GE(f.click_x, 0);
    ASSERT_LT(f.click_x, 160);
    ASSERT_GE(f.click_y, 0);
    ASSERT_LT(f.click_y, 120);
    EXPECT_FALSE(f.reason.empty());
    for (std::uint8_t code : fn::agent::grid_actions(f.click_x, f.click_y, 160, 120)) {
      if (a >= t.actions.size()) break;
      EXPECT_EQ(t.actions[a++], fn::sim::action_name(static_cast<fn::sim::Action>(code))) << "frame " << f.id;
    }
  }
  EXPECT_EQ(a, t.actions.size());
  // Rooms: the house has several, the trajectory goes through more than one.
  float travelled = 0;
  for (std::size_t i = 1; i < t.frames.size(); ++i) travelled += (t.frames[i].location - t.frames[i - 1].location).norm();
  EXPECT_GT(travelled, 5.0f);
}

TEST(Demonstrator, TheSeedFixesTheTrajectory) {
  const std::string d = temp_dir("again") + "/traj_train_003";
  demonstrate("gen:train/3", d, 7, small_camera());
  const LavnTrajectory a = read_trajectory(demo_dir()), b = read_trajectory(d);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_EQ(a.actions, b.actions);
  for (std::size_t i = 0; i < a.frames.size(); ++i) EXPECT_EQ(a.frames[i].click_x, b.frames[i].click_x);
  EXPECT_THROW(demonstrate("gen:nosuchsplit/1", temp_dir("bad") + "/t", 1, small_camera()), std::exception);
}

/// Frames whose next pose did not turn as their click's cell turns (every cell but the
/// top-middle one turns 15 degrees): the frames whose actions were not their click's.
int frames_not_turned_as_clicked(const LavnTrajectory& t) {
  int n = 0;
  for (std::size_t i = 0; i + 1 < t.frames.size(); ++i) {
    const auto& f = t.frames[i];
    const bool click_turns = fn::agent::grid_choice(f.click_x, f.click_y, 160, 120) != 1;
    const float turned = std::abs(fn::sim::wrap_angle(t.frames[i + 1].orientation - f.orientation));
    n += click_turns != (turned > 0.1f);
  }
  return n;
}

TEST(Demonstrator, ActionNoiseExecutesOtherCellsButKeepsTheDemonstratorsClicks) {
  EXPECT_EQ(frames_not_turned_as_clicked(read_trajectory(demo_dir())), 0);
  auto c = small_camera();
  c.action_noise = 0.5;
  const std::string d = temp_dir("noisy") + "/traj_train_003";
  demonstrate("gen:train/3", d, 7, c);
  const LavnTrajectory t = read_trajectory(d);
  ASSERT_GT(t.frames.size(), 10u);
  EXPECT_GT(frames_not_turned_as_clicked(t), int(t.frames.size()) / 10) << "about half the clicks are disturbed";
  for (const auto& f : t.frames) EXPECT_FALSE(f.reason.empty()) << "every frame keeps the demonstrator's click";
  // Noise 0 is the clean demonstrator, trajectory for trajectory.
  c.action_noise = 0;
  const std::string clean = temp_dir("clean") + "/traj_train_003";
  demonstrate("gen:train/3", clean, 7, c);
  EXPECT_EQ(read_trajectory(clean).actions, read_trajectory(demo_dir()).actions);
}

TEST(Clusters, ConsecutiveViewsShareClustersAndTheCacheIsReused) {
  const LavnTrajectory t = read_trajectory(demo_dir());
  ClusterConfig c;
  const TrajectoryClusters cl = trajectory_clusters(t, c);
  ASSERT_EQ(cl.cluster_of_frame.size(), t.frames.size());
  EXPECT_GT(cl.centre_frame.size(), 1u);
  EXPECT_LT(cl.centre_frame.size(), t.frames.size()) << "some frames join an earlier centre";
  for (std::size_t k = 0; k < cl.centre_frame.size(); ++k) EXPECT_EQ(cl.cluster_of_frame[std::size_t(cl.centre_frame[k])], int(k));
  for (std::size_t i = 0; i < cl.cluster_of_frame.size(); ++i)
    if (cl.confidence[i] < 1.0f) {
      EXPECT_GT(cl.confidence[i], c.psi);
    }
  ASSERT_TRUE(fs::exists(t.directory + "/clusters.json"));
  EXPECT_EQ(trajectory_clusters(t, c).cluster_of_frame, cl.cluster_of_frame);
  ClusterConfig strict = c;
  strict.psi = 0.95;  // a stricter psi makes more clusters (recomputed, not the cached ones)
  EXPECT_GE(cluster_trajectory(t, strict).centre_frame.size(), cl.centre_frame.size());
  std::ofstream(t.directory + "/clusters.json") << "{\"psi\": 0.71, \"detector\": \"orb\", \"cluster_of";
  EXPECT_THROW(trajectory_clusters(t, c), std::runtime_error);
  fs::remove(t.directory + "/clusters.json");
}

TEST(FrameSet, PlanesAreTheAgentsOwnInputs) {
  const LavnTrajectory t = read_trajectory(demo_dir());
  const FrameSet set = load_frame_set({demo_dir()}, 40, 30, 1);
  ASSERT_EQ(set.size(), t.frames.size());
  EXPECT_TRUE(fs::exists(demo_dir() + "/frames_40x30.bin"));
  const LavnImages im = load_frame(t, 3);
  std::vector<float> agent;
  fn::agent::append_frame(im.rgb.data(), im.depth.data(), im.width, im.height, nullptr, 0, 0, 4, 40, 30, agent);
  std::vector<float> ours(agent.size());
  set.append(3, 4, ours.data());
  for (std::size_t k = 0; k < agent.size(); ++k) ASSERT_NEAR(ours[k], agent[k], 1e-4f) << k;
  // The cache gives the same set; stacked variants take earlier frames, clamped to the first.
  const FrameSet again = load_frame_set({demo_dir()}, 40, 30, 1);
  EXPECT_EQ(again.rgb, set.rgb);
  EXPECT_EQ(set.earlier(1, 2), 0);
  std::vector<float> stacked(3 * 4 * set.plane());
  fill_variant(set, "rgbd3", {0}, stacked.data());
  EXPECT_TRUE(std::equal(stacked.begin(), stacked.begin() + long(4 * set.plane()), stacked.begin() + long(8 * set.plane())));
  EXPECT_NEAR(set.click[0], t.frames[0].click_x / 160.0f, 1e-6f);
}

TEST(FrameSet, ACacheWriteRemovesOnlyTheTemporariesOfWritersThatDied) {
  // A training killed while writing its frame cache leaves FILE.tmp.PID.N behind; the next writer
  // of that cache removes it, and keeps a living process's, which may be a write in progress.
  const pid_t dead = fork();
  ASSERT_GE(dead, 0);
  if (dead == 0) _exit(0);
  ASSERT_EQ(waitpid(dead, nullptr, 0), dead);
  const std::string cache = demo_dir() + "/frames_36x27.bin";
  fs::remove(cache);
  const std::string of_the_dead = cache + ".tmp." + std::to_string(dead) + ".0";
  const std::string of_the_living = cache + ".tmp.1.0";  // init never dies
  const std::string of_another_cache = demo_dir() + "/frames_40x30.bin.tmp." + std::to_string(dead) + ".0";
  for (const auto& f : {of_the_dead, of_the_living, of_another_cache}) std::ofstream(f) << "half a cache";
  load_frame_set({demo_dir()}, 36, 27, 1);
  EXPECT_TRUE(fs::exists(cache));
  EXPECT_FALSE(fs::exists(of_the_dead));
  EXPECT_TRUE(fs::exists(of_the_living));
  EXPECT_TRUE(fs::exists(of_another_cache)) << "another cache's writer removes its own temporaries";
  for (const auto& f : {of_the_living, of_another_cache, cache}) fs::remove(f);
}

TEST(Training, ASeedFixesTheResultAndAResumedRunEqualsAnUninterruptedOne) {
  FrameSet set = load_frame_set({demo_dir()}, 32, 24, 1);
  fn::nets::NetSpec spec;
  spec.kind = "waynet", spec.variant = "rgbd", spec.width = 4, spec.input_width = 32, spec.input_height = 24;
  const auto fill = [&](const std::vector<int>& rows, float* out) { fill_variant(set, spec.variant, rows, out); };
  std::vector<int> rows(set.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = int(i);
  auto predict = [&](const fn::nets::Net& n) { return predict_clicks(n, set, rows); };
  fn::nets::TrainOptions o;
  o.steps = 12, o.batch = 4, o.seed = 3;
  fn::nets::Net a(spec, 3), b(spec, 3);
  fn::nets::train_waynet(a, int(set.size()), fill, set.click, o);
  fn::nets::train_waynet(b, int(set.size()), fill, set.click, o);
  EXPECT_EQ(predict(a), predict(b));
  // Interrupted after 6 steps (a checkpoint), then resumed to 12.
  const std::string ckpt = temp_dir("ckpt") + "/w.ckpt";
  fn::nets::Net c(spec, 3);
  fn::nets::TrainOptions half = o;
  half.steps = 6, half.checkpoint = ckpt, half.checkpoint_every = 6;
  fn::nets::train_waynet(c, int(set.size()), fill, set.click, half);
  fn::nets::Net d(spec, 99);  // other initial weights: all of it must come from the checkpoint
  fn::nets::TrainOptions rest = o;
  rest.checkpoint = ckpt, rest.checkpoint_every = 100;
  fn::nets::train_waynet(d, int(set.size()), fill, set.click, rest);
  const auto pa = predict(a), pd = predict(d);
  for (std::size_t k = 0; k < pa.size(); ++k) ASSERT_NEAR(pa[k], pd[k], 1e-5f) << k;
  std::ofstream(ckpt, std::ios::trunc) << "not a checkpoint";
  fn::nets::Net e(spec, 3);
  EXPECT_THROW(fn::nets::train_waynet(e, int(set.size()), fill, set.click, rest), std::runtime_error);
}

// Where one view gets clicks in two places (a person goes left or right of an
// obstacle), regression learns their mean, between both; the heatmap head
// learns the more frequent place. The reason for the head.
TEST(Training, AHeatmapWayNetPredictsTheCommonClickWhereRegressionPredictsTheMean) {
  fn::nets::NetSpec spec;
  spec.kind = "waynet", spec.variant = "rgb", spec.width = 4, spec.input_width = 32, spec.input_height = 24;
  const std::size_t n = std::size_t(spec.input_channels() * 32 * 24);
  // Noise images that say nothing about the side (constant ones would leave batch norm nothing to normalise).
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> noise(0.0f, 1.0f);
  std::vector<float> inputs(200 * n), clicks;
  for (auto& v : inputs) v = noise(rng);
  for (int i = 0; i < 200; ++i) {
    const bool left = i % 10 < 7;  // 7 of 10 clicks at the left, 3 at the right
    clicks.push_back(left ? 0.15f : 0.85f);
    clicks.push_back(0.5f);
  }
  fn::nets::TrainOptions o;
  o.steps = 300, o.batch = 32, o.learning_rate = 1e-3;
  fn::nets::Net regress(spec, 1);
  fn::nets::train_waynet(regress, inputs, clicks, o);
  fn::nets::NetSpec hs = spec;
  hs.bins_x = 8, hs.bins_y = 6;
  fn::nets::Net heatmap(hs, 1);
  fn::nets::train_waynet(heatmap, inputs, clicks, o);
  // Fresh noise images: what the nets learned for any view like these.
  std::vector<float> probe(20 * n);
  for (auto& v : probe) v = noise(rng);
  std::vector<float> r(40), h(40);
  regress.forward(probe.data(), 20, r.data());
  heatmap.forward(probe.data(), 20, h.data());
  double mean_x = 0;
  int at_common = 0, at_a_mode = 0;
  for (int i = 0; i < 20; ++i) {
    const float x = h[std::size_t(2 * i)];
    mean_x += r[std::size_t(2 * i)] / 20.0;
    at_common += std::abs(x - 0.15f) < 0.07f;
    at_a_mode += std::abs(x - 0.15f) < 0.07f || std::abs(x - 0.85f) < 0.07f;
  }
  EXPECT_NEAR(mean_x, 0.7 * 0.15 + 0.3 * 0.85, 0.1) << "regression: the mean";
  EXPECT_EQ(at_a_mode, 20) << "heatmap: always a place people click, never between";
  EXPECT_GE(at_common, 12) << "heatmap: mostly the common one";
  EXPECT_NEAR(h[1], 0.5f, 0.1f);
  // The head's bins travel in the model file.
  const std::string file = temp_dir("heatmap") + "/w.pt";
  heatmap.save(file);
  const auto loaded = fn::nets::Net::load(file);
  EXPECT_EQ(loaded->spec().bins_x, 8);
  EXPECT_EQ(loaded->spec().bins_y, 6);
  float again[2];
  loaded->forward(probe.data(), 1, again);
  EXPECT_EQ(again[0], h[0]);
  EXPECT_EQ(again[1], h[1]);
}

TEST(Training, SmogAndMocoLowerTheirLossOnClusterPositives) {
  FrameSet set = load_frame_set({demo_dir()}, 32, 24, 1);
  const LavnTrajectory t = read_trajectory(demo_dir());
  const TrajectoryClusters cl = trajectory_clusters(t, ClusterConfig{});
  std::vector<std::vector<int>> members(cl.centre_frame.size());
  for (std::size_t i = 0; i < cl.cluster_of_frame.size(); ++i) members[std::size_t(cl.cluster_of_frame[i])].push_back(int(i));
  const auto positive = [&](int row, std::mt19937_64& rng) {
    const auto& m = members[std::size_t(cl.cluster_of_frame[std::size_t(row)])];
    return m[std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng)];
  };
  fn::nets::NetSpec spec;
  spec.kind = "encoder", spec.variant = "rgb", spec.width = 4, spec.input_width = 32, spec.input_height = 24, spec.outputs = 16;
  const auto fill = [&](const std::vector<int>& rows, float* out) { fill_variant(set, "rgb", rows, out); };
  for (const std::string method : {"smog", "moco"}) {
    fn::nets::Net net(spec, 1);
    std::vector<double> losses;
    fn::nets::TrainOptions o;
    o.steps = 60, o.batch = 16, o.report_every = 20;
    o.progress = [&](int, double l) { losses.push_back(l); };
    fn::nets::ContrastiveOptions c;
    c.method = method, c.groups = 8, c.queue = 64;
    fn::nets::train_encoder(net, int(set.size()), fill, positive, o, c);
    ASSERT_EQ(losses.size(), 3u);
    EXPECT_LT(losses.back(), losses.front()) << method;
    const auto f = encode_frames(net, set);
    double norm = 0;
    for (int k = 0; k < spec.outputs; ++k) norm += f[std::size_t(k)] * f[std::size_t(k)];
    EXPECT_NEAR(norm, spec.outputs, 1e-3) << "features have length sqrt(D): MSE = 2 - 2 cos";
  }
}

TEST(Evaluation, SpearmanIsARankCorrelation) {
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {10, 20, 30, 1000}), 1.0, 1e-12);
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-12);
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-12);
  EXPECT_THROW(spearman({1}, {1}), std::invalid_argument);
}
