// Navigation benchmarks over the test houses: grid build, geodesic field and
// point query, follower, and episode generation per category.
//   sim_bench --benchmark_filter=Nav
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_io.hpp"

using namespace fn::sim;

namespace {

struct House {
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<RayScene> rays;
  NavGrid grid;
};

House& house(int i) {
  static std::vector<std::unique_ptr<House>> cache(14);
  auto& h = cache[static_cast<std::size_t>(i)];
  if (!h) {
    h = std::make_unique<House>();
    h->scene = load_scene("gen:test/" + std::to_string(i));
    h->rays = std::make_unique<RayScene>(h->scene);
    h->grid = NavGrid::build(*h->rays);
  }
  return *h;
}

void BM_NavGridBuild(benchmark::State& st) {
  House& h = house(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(NavGrid::build(*h.rays));
  st.counters["cells"] = static_cast<double>(h.grid.width() * h.grid.height());
  st.counters["navigable_m2"] = static_cast<double>(h.grid.navigable_cell_count()) * 0.0025;
}
BENCHMARK(BM_NavGridBuild)->DenseRange(0, 13)->Unit(benchmark::kMillisecond);

// The storey search every scene load now does (floors.hpp): against the grid build above.
void BM_NavFindFloorLevels(benchmark::State& st) {
  House& h = house(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(find_floor_levels(*h.rays));
}
BENCHMARK(BM_NavFindFloorLevels)->DenseRange(0, 13, 13)->Unit(benchmark::kMillisecond);

void BM_NavGeodesicField(benchmark::State& st) {
  House& h = house(static_cast<int>(st.range(0)));
  std::mt19937_64 rng(1);
  for (auto _ : st) {
    st.PauseTiming();
    const auto g = h.grid.sample_navigable(rng, 1.5f);
    st.ResumeTiming();
    GeodesicField f(h.grid, *g);
    benchmark::DoNotOptimize(f.at(0, 0));
  }
}
BENCHMARK(BM_NavGeodesicField)->DenseRange(0, 13)->Unit(benchmark::kMillisecond);

void BM_NavGeodesicPointQuery(benchmark::State& st) {
  House& h = house(static_cast<int>(st.range(0)));
  std::mt19937_64 rng(2);
  const GeodesicField f(h.grid, *h.grid.sample_navigable(rng, 1.5f));
  std::vector<Eigen::Vector3f> pts;
  for (int k = 0; k < 1024; ++k) pts.push_back(*h.grid.sample_navigable(rng));
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(f.distance(pts[k++ & 1023]));
}
BENCHMARK(BM_NavGeodesicPointQuery)->Arg(0)->Arg(7)->Arg(13);

void BM_NavGeodesicDistanceTwoPoints(benchmark::State& st) {
  // geodesic_distance(a, b): a whole field per query, as a one-off caller pays.
  House& h = house(static_cast<int>(st.range(0)));
  std::mt19937_64 rng(3);
  for (auto _ : st) {
    st.PauseTiming();
    const auto a = *h.grid.sample_navigable(rng, 1.5f), b = *h.grid.sample_navigable(rng, 1.5f);
    st.ResumeTiming();
    benchmark::DoNotOptimize(geodesic_distance(h.grid, a, b));
  }
}
BENCHMARK(BM_NavGeodesicDistanceTwoPoints)->Arg(0)->Arg(7)->Arg(13)->Unit(benchmark::kMillisecond);

void BM_NavFollowerPath(benchmark::State& st) {
  House& h = house(0);
  std::mt19937_64 rng(4);
  std::size_t actions = 0, paths = 0;
  for (auto _ : st) {
    st.PauseTiming();
    Eigen::Vector3f s, g;
    GeodesicField* f = nullptr;
    do {
      s = *h.grid.sample_navigable(rng, 1.5f);
      g = *h.grid.sample_navigable(rng, 1.5f);
      delete f;
      f = new GeodesicField(h.grid, g);
    } while (!(f->distance(s) > 1.5f && f->distance(s) < 10.0f));
    st.ResumeTiming();
    const auto r = follow_shortest_path(*f, {s, 0.0f});
    actions += r.actions.size();
    ++paths;
    st.PauseTiming();
    delete f;
    st.ResumeTiming();
  }
  st.counters["actions_per_path"] = static_cast<double>(actions) / static_cast<double>(std::max<std::size_t>(paths, 1));
}
BENCHMARK(BM_NavFollowerPath)->Unit(benchmark::kMillisecond);

/// Time to fill 20 episodes of one category on house 0 (paper protocol), everything
/// else closed: shows how rare each category is in a generated house.
void BM_NavEpisodesPerCategory(benchmark::State& st) {
  House& h = house(static_cast<int>(st.range(1)));
  const int c = static_cast<int>(st.range(0));
  std::array<int, 6> quota{};
  quota[static_cast<std::size_t>(c)] = 20;
  std::uint64_t seed = 1;
  std::size_t got = 0, tried = 0;
  for (auto _ : st) {
    EpisodeGenerator gen(h.grid, EpisodeProtocol::paper(), "bench", seed++);
    got += gen.generate(quota, 5000).size();
    tried += gen.stats().paths_tried;
  }
  st.SetLabel(Category::from_index(c).name());
  st.counters["episodes"] = benchmark::Counter(static_cast<double>(got), benchmark::Counter::kIsRate);
  st.counters["paths_per_episode"] = static_cast<double>(tried) / static_cast<double>(std::max<std::size_t>(got, 1));
}
BENCHMARK(BM_NavEpisodesPerCategory)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
