// Renderer throughput over the 14 test houses: RGB-D frames/s at the paper's
// 640x480 and the networks' 128x96, on 1 and 2 threads (one shared RayScene
// per house, as the executor shares it), and the renderer's rays/s beside raw
// Embree packet tracing of the very same primary rays with no shading.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <map>
#include <mutex>
#include <memory>
#include <vector>

#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/image_io.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/scene_query.hpp"

namespace {

using namespace fn::sim;

struct House {
  std::shared_ptr<RayScene> rs;
  std::vector<Pose> poses;
};

/// Renderers per house for a camera size, kept for the whole run (their baked
/// textures are shared per RayScene and would otherwise be rebuilt per benchmark run).
std::vector<Renderer>& renderers(int w, int h);

/// The 14 test houses, 8 free poses each (room centres, 4 headings), built once.
const std::vector<House>& houses() {
  static const std::vector<House> h = [] {
    std::vector<House> out;
    for (const auto& spec : split_scene_specs("test")) {
      House house;
      house.rs = std::make_shared<RayScene>(load_scene(spec));
      for (const Room& r : house.rs->scene().rooms) {
        const Eigen::Vector2f c = 0.5f * (r.min_xz + r.max_xz);
        if (auto p = free_spot_near(*house.rs, {c.x(), 0, c.y()}))
          for (int k = 0; k < 4 && house.poses.size() < 8; ++k) house.poses.push_back({*p, k * 1.5707963f + 0.3f});
        if (house.poses.size() >= 8) break;
      }
      out.push_back(std::move(house));
    }
    return out;
  }();
  return h;
}

void BM_RenderRGBD(benchmark::State& state) {
  CameraConfig cam;
  cam.width = static_cast<int>(state.range(0));
  cam.height = static_cast<int>(state.range(1));
  const auto& hs = houses();
  auto& rend = renderers(cam.width, cam.height);
  RgbdFrame frame;
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 3;
  for (auto _ : state) {
    const std::size_t hi = i % hs.size();
    const auto& poses = hs[hi].poses;
    rend[hi].render(poses[(i / hs.size()) % poses.size()], frame);
    benchmark::DoNotOptimize(frame.rgb.data());
    ++i;
  }
  state.SetItemsProcessed(state.iterations());  // frames
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderRGBD)->Args({640, 480})->Args({128, 96})->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

/// Renderer vs raw Embree in one loop, so both see the same machine load. Each
/// iteration traces one pose per house raw (trace_primary), then renders the
/// same 14 poses: blocks rather than strict alternation, so neither side's
/// output buffers evict the other's working set on every frame.
void BM_RendererVsRawEmbree(benchmark::State& state) {
  CameraConfig cam;
  cam.width = static_cast<int>(state.range(0));
  cam.height = static_cast<int>(state.range(1));
  const auto& hs = houses();
  auto& rend = renderers(cam.width, cam.height);
  RgbdFrame frame;
  std::vector<float> t;
  double render_s = 0, raw_s = 0, render_cpu = 0, raw_cpu = 0;
  std::size_t round = 0;
  using clock = std::chrono::steady_clock;
  // This thread's CPU time as well: on a shared machine, wall blocks also count
  // the time the thread was preempted, which lands on either side at random.
  auto cpu_now = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  for (auto _ : state) {
    const double c0 = cpu_now();
    auto t0 = clock::now();
    for (std::size_t hi = 0; hi < hs.size(); ++hi) {
      rend[hi].trace_primary(hs[hi].poses[round % hs[hi].poses.size()], t);
      benchmark::DoNotOptimize(t.data());
    }
    auto t1 = clock::now();
    const double c1 = cpu_now();
    for (std::size_t hi = 0; hi < hs.size(); ++hi) {
      rend[hi].render(hs[hi].poses[round % hs[hi].poses.size()], frame);
      benchmark::DoNotOptimize(frame.rgb.data());
    }
    auto t2 = clock::now();
    const double c2 = cpu_now();
    raw_cpu += c1 - c0;
    render_cpu += c2 - c1;
    raw_s += std::chrono::duration<double>(t1 - t0).count();
    render_s += std::chrono::duration<double>(t2 - t1).count();
    ++round;
  }
  const double rays = static_cast<double>(state.iterations()) * hs.size() * cam.width * cam.height;
  state.counters["renderer_Mrays_s"] = rays / render_s / 1e6;
  state.counters["raw_embree_Mrays_s"] = rays / raw_s / 1e6;
  state.counters["ratio"] = raw_s / render_s;
  state.counters["ratio_cpu"] = raw_cpu / render_cpu;
}
BENCHMARK(BM_RendererVsRawEmbree)->Args({640, 480})->Args({128, 96})->Unit(benchmark::kMillisecond);

/// Raw single-ray Embree (rtcIntersect1) on the same primary rays: the other
/// common "raw throughput" baseline, for context beside the packet one.
void BM_RawEmbreeSingleRays(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const auto& hs = houses();
  auto& rend = renderers(w, h);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t hi = i % hs.size();
    const Pose& p = hs[hi].poses[(i / hs.size()) % hs[hi].poses.size()];
    const Eigen::Vector3f o = rend[hi].camera_position(p);
    // The camera basis from three pixel rays (d = centre + xc * right + yc * up), as the renderer builds them.
    const float f = rend[hi].focal_px(), cx = 0.5f * w, cy = 0.5f * h;
    const Eigen::Vector3f c0 = rend[hi].pixel_ray(p, cx, cy);
    const Eigen::Vector3f right = rend[hi].pixel_ray(p, cx + f, cy) - c0, up = c0 - rend[hi].pixel_ray(p, cx, cy + f);
    RTCScene scene = static_cast<RTCScene>(hs[hi].rs->embree_scene());
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    float sum = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Eigen::Vector3f d = c0 + ((x + 0.5f - cx) / f) * right - ((y + 0.5f - cy) / f) * up;
        RTCRayHit rh;
        rh.ray.org_x = o.x(); rh.ray.org_y = o.y(); rh.ray.org_z = o.z();
        rh.ray.dir_x = d.x(); rh.ray.dir_y = d.y(); rh.ray.dir_z = d.z();
        rh.ray.tnear = 0; rh.ray.tfar = 1e30f; rh.ray.time = 0; rh.ray.mask = ~0u; rh.ray.id = 0; rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &ctx, &rh);
        sum += rh.ray.tfar;
      }
    benchmark::DoNotOptimize(sum);
    ++i;
  }
  state.counters["raw_single_Mrays_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * w * h / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawEmbreeSingleRays)->Args({640, 480})->Args({128, 96})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_GenerateHouse(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(generate_house(seed++).triangle_count());
}
BENCHMARK(BM_GenerateHouse)->Unit(benchmark::kMillisecond);

void BM_BuildRayScene(benchmark::State& state) {
  const auto scene = load_scene("gen:test/0");
  for (auto _ : state) {
    RayScene rs(scene);
    benchmark::DoNotOptimize(rs.embree_scene());
  }
}
BENCHMARK(BM_BuildRayScene)->Unit(benchmark::kMillisecond);

/// The first Renderer on a fresh RayScene bakes every material to a mip chain.
void BM_FirstRendererOnHouse(benchmark::State& state) {
  const auto scene = load_scene("gen:test/0");
  const auto rs = std::make_shared<RayScene>(scene);
  state.counters["materials"] = static_cast<double>(scene->materials.size());
  state.counters["textures"] = static_cast<double>(scene->textures.size());
  for (auto _ : state) {
    Renderer r(rs, CameraConfig{});  // the only Renderer on rs: its Shading is rebuilt each time
    benchmark::DoNotOptimize(r.focal_px());
  }
}
BENCHMARK(BM_FirstRendererOnHouse)->Unit(benchmark::kMillisecond);

std::vector<Renderer>& renderers(int w, int h) {
  static std::map<std::pair<int, int>, std::vector<Renderer>> all;
  static std::mutex mu;
  std::lock_guard<std::mutex> lock(mu);
  auto& v = all[{w, h}];
  if (v.empty()) {
    CameraConfig cam;
    cam.width = w;
    cam.height = h;
    for (const auto& house : houses()) v.emplace_back(house.rs, cam);
  }
  return v;
}

/// FEUDALNAV_RENDER_DUMP=DIR: before benchmarking, write the first pose of every
/// test house at 640 x 480 as DIR/house_<i>.png and DIR/house_<i>.rgb (raw bytes),
/// to look at and to compare renderer versions bit for bit (also near_zero.rgb:
/// 3 m range with zero_out_of_range; outside.png/.rgb: a camera outside house 0,
/// so many rays miss). FEUDALNAV_RENDER_SCALAR=1 forces the renderer's scalar paths.
void write_raw(const std::string& path, const RgbdFrame& f) {
  if (std::FILE* fp = std::fopen(path.c_str(), "wb")) {
    std::fwrite(f.rgb.data(), 1, f.rgb.size(), fp);
    std::fwrite(f.depth.data(), sizeof(float), f.depth.size(), fp);
    std::fclose(fp);
  }
}

void dump_frames(const std::string& dir) {
  auto& rend = renderers(640, 480);
  const auto& hs = houses();
  for (std::size_t hi = 0; hi < hs.size(); ++hi) {
    const RgbdFrame f = rend[hi].render(hs[hi].poses[0]);
    const std::string base = dir + "/house_" + std::to_string(hi);
    write_png(base + ".png", frame_rgb(f));
    write_raw(base + ".rgb", f);
  }
  // The depth range rules and misses: near range with "no return" zeros, and a camera outside house 0.
  CameraConfig cam;
  cam.max_depth = 3.0f;
  cam.zero_out_of_range = true;
  Renderer near(hs[0].rs, cam);
  write_raw(dir + "/near_zero.rgb", near.render(hs[0].poses[0]));
  Eigen::Vector3f lo, hi;
  hs[0].rs->scene().bounds(lo, hi);
  const Pose outside{Eigen::Vector3f(0.5f * (lo.x() + hi.x()), 0.0f, hi.z() + 4.0f), 0.0f};
  const RgbdFrame f = rend[0].render(outside);
  write_png(dir + "/outside.png", frame_rgb(f));
  write_raw(dir + "/outside.rgb", f);
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* dir = std::getenv("FEUDALNAV_RENDER_DUMP")) dump_frames(dir);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
