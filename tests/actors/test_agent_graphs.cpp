// The FeudalNav graphs end to end with small models trained here on rendered
// frames: an encoder (contrastive, positives = consecutive frames of a
// shortest path) and a WayNet for every Table 2 variant (regressing the grid
// cell of the shortest path's next action). Every learned graph under graphs/
// runs on the test episodes; a seed fixes the results whatever the thread and
// pipeline counts.
#include <filesystem>
#include <fstream>

#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/actors/agent/net_input.hpp"
#include "feudalnav/actors/agent/worker_grid.hpp"
#include "agent_test_support.hpp"
#include "feudalnav/framework/core_gate.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/nets/train.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/renderer.hpp"

#ifndef FEUDALNAV_SOURCE_DIR
#error "FEUDALNAV_SOURCE_DIR must name the repository root"
#endif

namespace {

namespace nets = fn::nets;

constexpr int kNetW = 32, kNetH = 24;  // tiny inputs: ResNet-18 reduces them to 1 x 1

/// Frames along the shortest paths of the test episodes, with the click a
/// demonstrator would make for the path's next action.
struct Demonstrations {
  std::vector<std::shared_ptr<fn_Image>> rgb, depth;
  std::vector<float> clicks;     // x, y fractions per frame
  std::vector<int> next_frame;   // the following frame of the same path (itself at a path's end)
  std::vector<int> first_of_path;
};

std::shared_ptr<fn_Image> image_of(const std::uint8_t* data, int w, int h, int c, int encoding) {
  auto img = fn::make_image(std::uint32_t(w), std::uint32_t(h), std::uint32_t(c), std::uint8_t(encoding));
  std::memcpy(img->data._buffer, data, std::size_t(w) * h * c * (encoding ? 4 : 1));
  return img;
}

const Demonstrations& demonstrations() {
  static const Demonstrations d = [] {
    Demonstrations out;
    auto scene = std::make_shared<const fn::sim::RayScene>(fn::sim::load_scene("gen:test/0"));
    const auto grid = fn::sim::NavGrid::build(*scene);
    fn::sim::CameraConfig cam;
    cam.width = 64, cam.height = 48;
    const fn::sim::Renderer renderer(scene, cam);
    for (const auto& ep : fn::sim::read_episodes(fn::test::episode_file())) {
      const fn::sim::GeodesicField field(grid, ep.goal_position);
      fn::sim::AgentState s;
      s.position = ep.start_position;
      s.yaw = fn::sim::quaternion_to_yaw(ep.start_rotation);
      const auto path = fn::sim::follow_shortest_path(field, s);
      out.first_of_path.push_back(int(out.rgb.size()));
      for (std::size_t i = 0; i < path.actions.size() && i < 60; ++i) {
        const auto o = renderer.render({path.poses[i].position, path.poses[i].yaw});
        out.rgb.push_back(image_of(o.rgb.data(), 64, 48, 3, 0));
        out.depth.push_back(image_of(reinterpret_cast<const std::uint8_t*>(o.depth.data()), 64, 48, 1, 1));
        const int a = int(path.actions[i]);
        const float x = a == 2 ? 0.2f : a == 3 ? 0.8f : 0.5f, y = a == 0 ? 0.9f : 0.4f;
        out.clicks.push_back(x);
        out.clicks.push_back(y);
        out.next_frame.push_back(int(out.rgb.size()));
      }
      out.next_frame.back() = int(out.rgb.size()) - 1;
    }
    return out;
  }();
  return d;
}

struct TrainedModels {
  std::string dir, encoder, bc;
  std::map<std::string, std::string> waynet;  // variant -> file
  std::map<std::string, std::pair<double, double>> losses;  // model -> (first, last) reported loss
};

nets::TrainOptions tiny_training(std::vector<double>* losses) {
  nets::TrainOptions o;
  o.steps = 40;
  o.batch = 8;
  o.learning_rate = 3e-3;
  o.report_every = 10;
  o.progress = [losses](int, double loss) { losses->push_back(loss); };
  return o;
}

const TrainedModels& models() {
  static const TrainedModels m = [] {
    TrainedModels t;
    t.dir = ::testing::TempDir() + "/feudalnav_models_" + std::to_string(getpid());
    std::filesystem::create_directories(t.dir);
    const Demonstrations& d = demonstrations();
    const int n = int(d.rgb.size());

    nets::NetSpec es;
    es.kind = "encoder", es.variant = "rgb", es.width = 4, es.input_height = kNetH, es.input_width = kNetW, es.outputs = 8;
    nets::Net encoder(es, 1);
    std::vector<float> rgb_inputs;
    for (int i = 0; i < n; ++i) fn::agent::append_frame(*d.rgb[std::size_t(i)], nullptr, nullptr, 3, kNetW, kNetH, rgb_inputs);
    std::vector<double> losses;
    nets::train_encoder(encoder, rgb_inputs, d.next_frame, tiny_training(&losses));
    t.losses["encoder"] = {losses.front(), losses.back()};
    t.encoder = t.dir + "/encoder.pt";
    encoder.save(t.encoder);

    // The maps WayNet learns from: the memory proxy map of each path so far, drawn with the trained encoder.
    std::vector<std::shared_ptr<fn_Image>> maps(static_cast<std::size_t>(n));
    fn::agent::MpmConfig mc;
    mc.alpha = 1e-3, mc.map_width = kNetW, mc.map_height = kNetH;
    fn::agent::MemoryProxyMap mpm(mc);
    std::vector<float> f(8);
    for (int i = 0; i < n; ++i) {
      if (std::find(d.first_of_path.begin(), d.first_of_path.end(), i) != d.first_of_path.end()) mpm.clear();
      encoder.forward(rgb_inputs.data() + std::size_t(i) * 3 * kNetW * kNetH, 1, f.data());
      mpm.add(Eigen::Map<const Eigen::VectorXf>(f.data(), 8));
      maps[std::size_t(i)] = image_of(mpm.draw().data(), kNetW, kNetH, 3, 0);
    }
    for (const std::string& variant : nets::variant_names()) {
      nets::NetSpec ws;
      ws.variant = variant, ws.width = 4, ws.input_height = kNetH, ws.input_width = kNetW;
      const int fc = nets::variant_frame_channels(variant), frames = nets::variant_frames(variant);
      std::vector<float> inputs;
      for (int i = 0; i < n; ++i)
        for (int k = frames - 1; k >= 0; --k) {
          int j = i;  // k firings back along the same path, the first frame repeated before it began
          for (int b = 0; b < k && std::find(d.first_of_path.begin(), d.first_of_path.end(), j) == d.first_of_path.end(); ++b) --j;
          fn::agent::append_frame(*d.rgb[std::size_t(j)], d.depth[std::size_t(j)].get(), maps[std::size_t(j)].get(), fc,
                                  kNetW, kNetH, inputs);
        }
      nets::Net net(ws, 2);
      losses.clear();
      nets::train_waynet(net, inputs, d.clicks, tiny_training(&losses));
      t.losses["waynet-" + variant] = {losses.front(), losses.back()};
      t.waynet[variant] = t.dir + "/waynet-" + variant + ".pt";
      net.save(t.waynet[variant]);
    }
    // The behaviour-cloning baseline on the same clicks, as the grid's choices, in windows of 8 along each path.
    nets::NetSpec bs;
    bs.kind = "bc", bs.variant = "rgbd", bs.width = 4, bs.input_height = kNetH, bs.input_width = kNetW;
    bs.outputs = fn::agent::kGridChoices, bs.hidden = 16;
    std::vector<float> rgbd;
    std::vector<int> labels, starts;
    for (int i = 0; i < n; ++i) {
      fn::agent::append_frame(*d.rgb[std::size_t(i)], d.depth[std::size_t(i)].get(), nullptr, 4, kNetW, kNetH, rgbd);
      labels.push_back(fn::agent::grid_choice(d.clicks[2 * std::size_t(i)], d.clicks[2 * std::size_t(i) + 1], 1, 1));
    }
    for (std::size_t p = 0; p < d.first_of_path.size(); ++p) {
      const int end = p + 1 < d.first_of_path.size() ? d.first_of_path[p + 1] : n;
      for (int s0 = d.first_of_path[p]; s0 + 8 <= end; ++s0) starts.push_back(s0);
    }
    const std::size_t per = std::size_t(4 * kNetW * kNetH);
    const nets::BatchFill fill = [&](const std::vector<int>& rows, float* out) {
      for (std::size_t i = 0; i < rows.size(); ++i) std::copy_n(rgbd.begin() + long(std::size_t(rows[i]) * per), per, out + i * per);
    };
    nets::Net bc(bs, 4);
    losses.clear();
    nets::TrainOptions bo = tiny_training(&losses);
    bo.batch = 4;
    nets::train_bc(bc, fill, labels, starts, 8, bo);
    t.losses["bc"] = {losses.front(), losses.back()};
    t.bc = t.dir + "/bc.pt";
    bc.save(t.bc);
    return t;
  }();
  return m;
}

/// A graph file of the repository on the test episodes with the tiny models.
fn::GraphSpec learned_graph(const std::string& file) {
  fn::GraphSpec g = fn::load_graph_file(std::string(FEUDALNAV_SOURCE_DIR) + "/" + file);
  std::map<std::string, std::string> params;
  for (const auto& a : g.actors) {
    if (a.type == "MemoryProxyMap") {
      params[a.name + ".encoder"] = models().encoder;
      params[a.name + ".alpha"] = "0.01";
      params[a.name + ".map_width"] = std::to_string(kNetW);
      params[a.name + ".map_height"] = std::to_string(kNetH);
    }
    if (a.type == "WayNet") params[a.name + ".model"] = models().waynet.at(a.params.at("variant").scalar);
    if (a.type == "BehaviourCloning") params[a.name + ".model"] = models().bc;
  }
  return fn::test::graph_on_test_episodes(g, params);
}

TEST(AgentTraining, TinyModelsLearnFromRenderedFrames) {
  for (const auto& [name, loss] : models().losses) EXPECT_LT(loss.second, loss.first) << name << " did not learn";
}

TEST(AgentTraining, AModelFileSaysWhatItIsAndBadFilesAreRefusedByName) {
  const auto net = nets::Net::load(models().waynet.at("rgbd_mpm3"));
  EXPECT_EQ(net->spec().variant, "rgbd_mpm3");
  EXPECT_EQ(net->spec().input_channels(), 21);
  const std::string bad = models().dir + "/not_a_model.pt";
  std::ofstream(bad) << "hello";
  for (const std::string& f : {bad, models().dir + "/missing.pt"}) {
    try {
      nets::Net::load(f);
      FAIL() << f << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
}

TEST(AgentGraphs, EveryLearnedGraphRunsEndToEnd) {
  for (const char* file : {"graphs/feudalnav.yaml", "graphs/stacked_feudalnav.yaml", "graphs/ablations/waynet_rgb.yaml",
                           "graphs/ablations/waynet_rgbd.yaml", "graphs/ablations/waynet_rgbd3.yaml",
                           "graphs/ablations/hlm_every_1.yaml", "graphs/ablations/hlm_every_4.yaml",
                           "graphs/ablations/paper_stop_rule.yaml", "graphs/baselines/bc.yaml"}) {
    const auto results = fn::test::run_graph(learned_graph(file), 2, 2);
    ASSERT_EQ(results.size(), 2u) << file;
    for (const auto& r : results) {
      ASSERT_EQ(r.status, "ok") << file << ": " << r.error;
      EXPECT_GT(r.numbers.at("actions"), 0) << file;
      if (r.message_counts.count("mlm.waypoint")) {
        EXPECT_EQ(r.message_counts.at("mlm.waypoint"), (r.ticks + 1) / 2) << file << ": WayNet fires every 2 ticks";
      }
    }
  }
}

TEST(AgentGraphs, TheLearningFreeTwinRunsEndToEnd) {
  const auto results = fn::test::run_graph(
      fn::test::graph_on_test_episodes(fn::load_graph_file(std::string(FEUDALNAV_SOURCE_DIR) + "/graphs/baselines/feudal_depth_twin.yaml")), 2, 2);
  for (const auto& r : results) ASSERT_EQ(r.status, "ok") << r.error;
}

// The second goal cue through the real matcher and worker: with a threshold every view passes
// it stops the agent on its second tick (two ticks in a row), and the result says why; gated
// off by the goal's keypoints it is not in use and the episode is the one without it.
TEST(AgentGraphs, TheViewCueStopsTheAgentAndTheResultSaysWhich) {
  const std::string twin = std::string(FEUDALNAV_SOURCE_DIR) + "/graphs/baselines/feudal_depth_twin.yaml";
  const auto on = fn::test::run_graph(
      fn::test::graph_on_test_episodes(fn::load_graph_file(twin), {{"matcher.view_cue", "true"},
                                                                   {"matcher.view_threshold", "-1"},
                                                                   {"matcher.view_max_goal_keypoints", "1000000"}}),
      1, 2);
  for (const auto& r : on) {
    ASSERT_EQ(r.status, "ok") << r.error;
    EXPECT_EQ(r.end_reason, "stop");
    EXPECT_EQ(r.ticks, 3u);  // the stop written on tick 1 (the second above the threshold) ends tick 2
    EXPECT_EQ(r.texts.at("stop_cue"), "view");
    EXPECT_EQ(r.numbers.at("view_cue"), 1.0);
    EXPECT_GT(r.numbers.at("goal_keypoints"), 0.0);
  }
  const auto gated = fn::test::run_graph(
      fn::test::graph_on_test_episodes(fn::load_graph_file(twin), {{"matcher.view_cue", "true"},
                                                                   {"matcher.view_threshold", "-1"},
                                                                   {"matcher.view_max_goal_keypoints", "0"}}),
      1, 2);
  // The sparse goals' lower FAST threshold, gated off the same way, changes nothing either.
  const auto sparse_gated = fn::test::run_graph(
      fn::test::graph_on_test_episodes(fn::load_graph_file(twin), {{"matcher.sparse_fast_threshold", "4"},
                                                                   {"matcher.sparse_goal_keypoints", "0"}}),
      1, 2);
  const auto off = fn::test::run_graph(fn::test::graph_on_test_episodes(fn::load_graph_file(twin)), 1, 2);
  for (std::size_t i = 0; i < gated.size(); ++i) {
    ASSERT_EQ(gated[i].status, "ok") << gated[i].error;
    EXPECT_EQ(gated[i].numbers.at("view_cue"), 0.0);
    EXPECT_EQ(gated[i].digests.at("worker.action"), off.at(i).digests.at("worker.action")) << "episode " << i;
    EXPECT_EQ(gated[i].ticks, off.at(i).ticks);
    EXPECT_EQ(sparse_gated.at(i).numbers.at("sparse_goal"), 0.0);
    EXPECT_EQ(sparse_gated.at(i).digests.at("matcher.match"), off.at(i).digests.at("matcher.match")) << "episode " << i;
  }
}

TEST(AgentGraphs, ASeedFixesFeudalNavAndBehaviourCloningWhateverTheThreadsAndPipelines) {
  for (const char* file : {"graphs/feudalnav.yaml", "graphs/baselines/bc.yaml"}) {
    const auto g = learned_graph(file);
    const auto base = fn::test::run_graph(g, 1, 4, 1);
    for (auto [threads, pipelines] : {std::pair{2, 1}, std::pair{2, 4}, std::pair{1, 4}}) {
      const auto other = fn::test::run_graph(g, threads, 4, pipelines);
      ASSERT_EQ(other.size(), base.size());
      for (std::size_t i = 0; i < base.size(); ++i) {
        ASSERT_EQ(base[i].status, "ok") << base[i].error;
        EXPECT_EQ(other[i].digests, base[i].digests) << file << ": " << threads << " threads, " << pipelines << " pipelines, episode " << i;
        EXPECT_EQ(other[i].numbers, base[i].numbers);
      }
    }
  }
}

TEST(AgentGraphs, BatchedInferenceGivesTheSameActionsAsUnbatched) {
  auto g = learned_graph("graphs/feudalnav.yaml");
  auto run = [&](bool batched, std::map<std::string, std::pair<std::uint64_t, std::uint64_t>>* stats) {
    auto spec = g;
    fn::test::set_param(spec, "mlm", "batched", batched ? "true" : "false");
    fn::test::set_param(spec, "hlm", "batched", batched ? "true" : "false");
    fn::ExecutorOptions o;
    o.threads = 2;
    o.pipelines = 4;
    o.digest = true;
    fn::Executor ex(spec, o);
    auto r = ex.run(fn::make_episodes(4, 3));
    if (stats) *stats = ex.resources().core_gate()->stats();
    return r;
  };
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> stats;
  const auto batched = run(true, &stats), unbatched = run(false, nullptr);
  ASSERT_EQ(batched.size(), unbatched.size());
  for (std::size_t i = 0; i < batched.size(); ++i) {
    ASSERT_EQ(batched[i].status, "ok") << batched[i].error;
    EXPECT_EQ(batched[i].digests, unbatched[i].digests) << "episode " << i;
  }
  const auto& waynet = stats.at("net:" + models().waynet.at("rgbd_mpm"));
  EXPECT_GT(waynet.second, waynet.first) << "requests of several pipelines were never batched";
}

}  // namespace
