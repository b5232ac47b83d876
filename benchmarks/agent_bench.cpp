// Cost per step of each FeudalNav stage at the paper's 640 x 480 on one
// thread: render, goal matcher (ORB detect + match + RANSAC), worker
// re-finding (ORB detect + homography), Hamming k-NN (OpenCV's and ours), network input assembly, encoder and
// WayNet forward passes at the default size (ResNet-18, width 32, 96 x 128;
// batch 1, 2, 4, 8 per sample), memory proxy map update + draw, and a WayNet
// training step at the bundled size beside the paper's full network (what the
// 60-minute training budget traded). The weights are untrained (cost does not
// depend on them).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <random>

#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/actors/agent/net_input.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/nets/net.hpp"
#include "feudalnav/nets/train.hpp"
#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/actors/vision/hamming_knn.hpp"
#include "feudalnav/actors/vision/keypoints.hpp"

namespace {

using namespace fn;

struct Scene {
  std::shared_ptr<const sim::RayScene> rays = std::make_shared<const sim::RayScene>(sim::load_scene("gen:test/0"));
  sim::Renderer renderer{rays, sim::CameraConfig{}};
  sim::Pose pose{Eigen::Vector3f(0, 0, 0), 0};
  std::shared_ptr<fn_Image> rgb, depth;
  Scene() {
    const auto grid = sim::NavGrid::build(*rays);
    // The navigable cell nearest the grid's middle: a view into a room.
    int best = -1;
    for (int j = 0; j < grid.height(); ++j)
      for (int i = 0; i < grid.width(); ++i) {
        const int d = std::abs(i - grid.width() / 2) + std::abs(j - grid.height() / 2);
        if (grid.navigable_cell(i, j) && (best < 0 || d < best)) best = d, pose.position = grid.cell_center(i, j);
      }
    rgb = make_image(640, 480, 3, 0);
    depth = make_image(640, 480, 1, 1);
    renderer.render(pose, rgb->data._buffer, reinterpret_cast<float*>(depth->data._buffer));
  }
  cv::Mat view() const { return cv::Mat(480, 640, CV_8UC3, rgb->data._buffer); }
};
const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_Render(benchmark::State& st) {
  const Scene& s = scene();
  for (auto _ : st) s.renderer.render(s.pose, s.rgb->data._buffer, reinterpret_cast<float*>(s.depth->data._buffer));
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);

void BM_GoalMatcher(benchmark::State& st) {
  vision::KeypointMatcher m(vision::Detector::Orb, 1000, 0.8);
  const auto goal = m.detect(scene().view());
  for (auto _ : st) benchmark::DoNotOptimize(m.match(goal, m.detect(scene().view()), vision::Geometry::Fundamental));
}
BENCHMARK(BM_GoalMatcher)->Unit(benchmark::kMillisecond);

void BM_WorkerRefind(benchmark::State& st) {
  vision::KeypointMatcher m(vision::Detector::Orb, 500, 0.8);
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8U);
  mask(cv::Rect(272, 192, 97, 97)).setTo(255);
  const auto crop = m.detect(scene().view(), mask);
  for (auto _ : st) benchmark::DoNotOptimize(m.match(crop, m.detect(scene().view()), vision::Geometry::Homography));
}
BENCHMARK(BM_WorkerRefind)->Unit(benchmark::kMillisecond);

// The goal matcher's two-nearest-neighbour search of 1000 ORB descriptors in
// 1000 (the view against itself): OpenCV's BFMatcher (arg 0) against
// vision::hamming_knn2 with the fastest search this CPU has (arg 1; its name is
// the label) and with the scalar popcnt one (arg 2). All give the same matches.
void BM_HammingKnn(benchmark::State& st) {
  cv::setNumThreads(1);  // as in a run: the executor leaves OpenCV one thread per firing
  vision::KeypointMatcher m(vision::Detector::Orb, 1000, 0.8);
  const auto f = m.detect(scene().view());
  cv::BFMatcher opencv(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  const auto code = st.range(0) == 2 ? vision::HammingCode::Popcnt : vision::HammingCode::Fastest;
  st.SetLabel(st.range(0) == 0 ? "opencv" : vision::hamming_search_name(code, f.descriptors.cols));
  for (auto _ : st) {
    if (st.range(0) == 0) opencv.knnMatch(f.descriptors, f.descriptors, knn, 2);
    else knn = vision::hamming_knn2(f.descriptors, f.descriptors, code);
    benchmark::DoNotOptimize(knn.data());
  }
  st.counters["descriptors"] = double(f.descriptors.rows);
}
BENCHMARK(BM_HammingKnn)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_NetInput(benchmark::State& st) {
  auto map = make_image(128, 96, 3, 0);
  std::vector<float> in;
  for (auto _ : st) {
    in.clear();
    agent::append_frame(*scene().rgb, scene().depth.get(), map.get(), 7, 128, 96, in);
  }
}
BENCHMARK(BM_NetInput)->Unit(benchmark::kMillisecond);

void BM_Net(benchmark::State& st, const char* kind, const char* variant, int outputs) {
  nets::set_torch_threads(int(st.range(1)));
  nets::NetSpec s;
  s.kind = kind, s.variant = variant, s.outputs = outputs;
  const nets::Net net(s, 1);
  const int batch = int(st.range(0));
  std::vector<float> in(std::size_t(batch) * std::size_t(s.input_channels()) * 96 * 128, 0.5f), out(std::size_t(batch * outputs));
  for (auto _ : st) net.forward(in.data(), batch, out.data());
  nets::set_torch_threads(1);
  // Wall time per sample (a 2-thread run's CPU time counts both threads).
  st.counters["per_sample"] = benchmark::Counter(double(batch), benchmark::Counter::kIsIterationInvariantRate |
                                                                    benchmark::Counter::kInvert);
}
// Args: batch, intra-op threads (2 = a batch run while every other pipeline waits).
BENCHMARK_CAPTURE(BM_Net, waynet_rgbd_mpm, "waynet", "rgbd_mpm", 2)
    ->Args({1, 1})->Args({2, 1})->Args({4, 1})->Args({8, 1})->Args({2, 2})->Args({4, 2})->Args({8, 2})
    ->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Net, encoder_rgb, "encoder", "rgb", 128)->Args({1, 1})->Unit(benchmark::kMillisecond);

// One optimiser step of WayNet (RGB-D + MPM, heatmap head, batch 32, 1 thread)
// at a first-stage width and input size: the bundled 16 at 96 x 72 against
// wider networks on larger inputs, up to the paper's full ResNet-18 (64) on the
// camera's 640 x 480. The bundled schedule is 8000 such steps. The largest
// takes about 40 s a step: filter it out for a quick run.
void BM_WayNetTrainStep(benchmark::State& st) {
  nets::set_torch_threads(1);
  nets::NetSpec s;
  s.variant = "rgbd_mpm", s.width = int(st.range(0)), s.input_width = int(st.range(1)), s.input_height = int(st.range(2));
  s.bins_x = 16, s.bins_y = 12;
  nets::Net net(s, 1);
  constexpr int kBatch = 32;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> inputs(std::size_t(kBatch) * std::size_t(s.input_channels()) * std::size_t(s.input_height * s.input_width));
  for (auto& v : inputs) v = u(rng);
  std::vector<float> targets(2 * kBatch);
  for (auto& v : targets) v = u(rng);
  nets::TrainOptions o;
  o.steps = 1, o.batch = kBatch;
  for (auto _ : st) benchmark::DoNotOptimize(nets::train_waynet(net, inputs, targets, o));
  st.counters["samples_per_s"] = benchmark::Counter(double(kBatch), benchmark::Counter::kIsIterationInvariantRate);
}
// Args: first-stage width, input width, input height.
BENCHMARK(BM_WayNetTrainStep)
    ->Args({16, 96, 72})->Args({32, 96, 72})->Args({64, 96, 72})->Args({16, 320, 240})->Args({64, 320, 240})
    ->Args({64, 640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MpmUpdateAndDraw(benchmark::State& st) {
  agent::MpmConfig c;
  c.alpha = 0.5;
  agent::MemoryProxyMap mpm(c);
  std::mt19937 rng(1);
  std::normal_distribution<float> n(0, 1);
  const int clusters = int(st.range(0));
  for (int i = 0; i < clusters; ++i) {
    Eigen::VectorXf f(128);
    for (auto& v : f) v = n(rng);
    mpm.add(f);
  }
  Eigen::VectorXf f = mpm.clusters()[0].centre;
  for (auto _ : st) {
    mpm.add(f);  // joins a cluster: no relayout (the common case)
    benchmark::DoNotOptimize(mpm.draw());
  }
}
BENCHMARK(BM_MpmUpdateAndDraw)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

// The rare, costly case: a new cluster re-runs Isomap over every centre
// (distances, k-NN shortest paths, classical MDS with a full eigensolve).
void BM_MpmRelayout(benchmark::State& st) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd points(st.range(0), 128);
  for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = n(rng);
  for (auto _ : st) benchmark::DoNotOptimize(agent::isomap_2d(points, 5));
}
BENCHMARK(BM_MpmRelayout)->Arg(50)->Arg(100)->Arg(200)->Arg(360)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
