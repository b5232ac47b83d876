// `feudalnav compare-walkable`: the rays grid against Recast's on the scenes of
// an episode set: navigable area per storey, and every episode's geodesic
// length on both (median and p95 differences), so that a change of walkable
// surface is measured before episodes or results depend on it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/actors/sim_assets.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_io.hpp"

namespace {

/// The q-quantile of `v` (sorted copy, nearest rank).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * double(v.size())) - 1));
  return v[k];
}

int run_compare_walkable(const std::vector<std::string>& argv) {
  std::string episodes_arg, csv;
  namespace cli = fn::tools::cli;
  auto app = cli::make_app(
      "compare-walkable",
      "Builds each scene's navigation grid twice, with rays (the default) and with Recast's heightfield\n"
      "(--walkable recast), on the scenes of an episode set, and prints per scene and storey the navigable\n"
      "area of both, then every episode's geodesic start-goal length on both grids: the median and p95 of\n"
      "the differences, and the episodes whose start or goal one grid does not reach. The episodes'\n"
      "scene files are found as a run finds them (relative to the episode file).");
  app->add_option("EPISODES", episodes_arg, "an episode directory (six category files) or one .json.gz file")
      ->required();
  cli::out(*app, csv, "also write one CSV row per episode (id, scene, category, both lengths, the file's)");
  return cli::run("compare-walkable", *app, argv, [&] {
    fn::Resources resources;
    const auto list = fn::actors::episode_list(resources, episodes_arg);  // as the simulator reads it
    const std::vector<fn::sim::Episode>& episodes = *list;
    std::map<std::string, std::vector<const fn::sim::Episode*>> by_scene;
    for (const auto& e : episodes) by_scene[e.scene_id].push_back(&e);
    std::ofstream rows;
    if (!csv.empty()) {
      rows.open(csv);
      if (!rows) throw std::runtime_error(csv + ": cannot write");
      rows << "episode_id,scene_id,category,geodesic_rays,geodesic_recast,length_shortest\n";
    }
    fn::sim::NavGridConfig rays_cfg, recast_cfg;
    recast_cfg.surface = fn::sim::WalkableSurface::Recast;
    std::vector<double> diff, rel;
    std::size_t unreachable_recast = 0, unreachable_rays = 0, off_recast = 0;
    double area_rays = 0, area_recast = 0;
    std::printf("%-48s %10s %12s %8s\n", "scene (storey)", "rays m2", "recast m2", "ratio");
    for (const auto& [scene_id, eps] : by_scene) {
      const std::string spec = fn::sim::scene_spec_for(scene_id);
      const auto rays = std::make_shared<const fn::sim::RayScene>(fn::sim::load_scene(spec));
      const fn::sim::FloorGrids grids_rays(rays, rays_cfg), grids_recast(rays, recast_cfg);
      std::map<const fn::sim::NavGrid*, const fn::sim::NavGrid*> storeys;  // rays grid -> recast grid
      for (const fn::sim::Episode* e : eps) {
        const auto& a = grids_rays.at(e->start_position.y());
        const auto& b = grids_recast.at(e->start_position.y());
        storeys.emplace(&a, &b);
        // The same goal field for every start would be cheaper, but episodes rarely share goals.
        const float la = fn::sim::GeodesicField(a, e->goal_position).distance(e->start_position);
        const float lb = fn::sim::GeodesicField(b, e->goal_position).distance(e->start_position);
        off_recast += !b.is_navigable(e->start_position) || !b.is_navigable(e->goal_position);
        unreachable_rays += !std::isfinite(la);
        unreachable_recast += !std::isfinite(lb);
        if (std::isfinite(la) && std::isfinite(lb)) {
          diff.push_back(std::abs(double(lb) - double(la)));
          rel.push_back(std::abs(double(lb) - double(la)) / std::max(1e-6, double(la)));
        }
        if (rows)
          rows << e->episode_id << ',' << scene_id << ',' << (e->category ? e->category->name() : "") << ',' << la
               << ',' << lb << ',' << e->length_shortest << '\n';
      }
      for (const auto& [a, b] : storeys) {
        const double cell_m2 = double(a->cell_size()) * a->cell_size();
        const double ma = double(a->navigable_cell_count()) * cell_m2, mb = double(b->navigable_cell_count()) * cell_m2;
        area_rays += ma;
        area_recast += mb;
        std::string where = spec;
        if (a->config().floor_level) where += " (" + std::to_string(*a->config().floor_level).substr(0, 5) + " m)";
        std::printf("%-48s %10.1f %12.1f %8.3f\n", where.c_str(), ma, mb, ma > 0 ? mb / ma : NAN);
      }
      std::fflush(stdout);
    }
    std::printf("%-48s %10.1f %12.1f %8.3f\n", "all", area_rays, area_recast, area_rays > 0 ? area_recast / area_rays : NAN);
    std::printf("\n%zu episodes; geodesic length, recast against rays: |difference| median %.3f m, p95 %.3f m; "
                "relative median %.2f %%, p95 %.2f %%\n",
                episodes.size(), quantile(diff, 0.5), quantile(diff, 0.95), 100 * quantile(rel, 0.5),
                100 * quantile(rel, 0.95));
    std::printf("unreachable (start or goal off the grid, or no path): %zu on rays, %zu on recast\n", unreachable_rays,
                unreachable_recast);
    std::printf("episodes whose start or goal is outside Recast's navigable cells (snapped, within 0.5 m): %zu\n",
                off_recast);
    if (!csv.empty()) std::printf("wrote %s\n", csv.c_str());
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("compare-walkable", "the rays grid against Recast's on an episode set's scenes: area, geodesic lengths",
                  run_compare_walkable);
