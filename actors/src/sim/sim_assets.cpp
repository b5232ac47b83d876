#include "feudalnav/actors/sim_assets.hpp"

#include <filesystem>
#include <stdexcept>

#include "feudalnav/sim/scene_io.hpp"

namespace fn::actors {

std::shared_ptr<const SceneAssets> scene_assets(Resources& resources, const std::string& scene_spec,
                                                const sim::CameraConfig& camera, double floor_band,
                                                sim::WalkableSurface surface) {
  const std::string key = "scene:" + scene_spec + ":" + std::to_string(camera.width) + "x" +
                          std::to_string(camera.height) + "@" + std::to_string(camera.hfov_deg) + "/" +
                          std::to_string(camera.sensor_height) + (floor_band > 0 ? "|band " + std::to_string(floor_band) : "") +
                          (surface != sim::WalkableSurface::Rays ? std::string("|") + sim::walkable_surface_name(surface) : "");
  return resources.get<SceneAssets>(key, [&] {
    auto assets = std::make_shared<SceneAssets>();
    assets->rays = std::make_shared<const sim::RayScene>(sim::load_scene(scene_spec));
    assets->renderer = std::make_unique<sim::Renderer>(assets->rays, camera);
    sim::NavGridConfig grid;
    if (floor_band > 0) grid.floor_band = float(floor_band), grid.band_every_storey = true;
    grid.surface = surface;
    assets->grids = std::make_unique<sim::FloorGrids>(assets->rays, grid);
    assets->spec = scene_spec;
    return std::shared_ptr<const SceneAssets>(assets);
  });
}

const sim::NavGrid& SceneAssets::grid_at(float y) const {
  try {
    return grids->at(y);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(spec + ": " + e.what());  // the file, not only the scene's name
  }
}

namespace {

/// The episodes of one directory (its six category files, interleaved) or one file.
std::vector<sim::Episode> episodes_of(const std::string& path) {
  std::vector<sim::Episode> all;
  if (std::filesystem::is_directory(path)) {
    std::vector<std::vector<sim::Episode>> per_category;
    for (const auto& c : sim::all_categories()) {
      const std::string file = sim::category_episode_file(path, c);
      if (std::filesystem::exists(file)) per_category.push_back(sim::read_episodes(file));
    }
    if (per_category.empty())
      throw std::runtime_error("episode directory " + path +
                               " holds no {straight,curved}_{easy,medium,hard}.json.gz (make them with "
                               "`feudalnav gen-episodes --out " + path + "`)");
    for (std::size_t i = 0;; ++i) {
      bool any = false;
      for (const auto& cat : per_category)
        if (i < cat.size()) all.push_back(cat[i]), any = true;
      if (!any) break;
    }
  } else {
    all = sim::read_episodes(path);
  }
  if (all.empty()) throw std::runtime_error("no episodes in " + path);
  return all;
}

}  // namespace

std::shared_ptr<const std::vector<sim::Episode>> episode_list(Resources& resources, const std::string& paths) {
  return resources.get<std::vector<sim::Episode>>("episodes:" + paths, [&] {
    auto all = std::make_shared<std::vector<sim::Episode>>();
    std::size_t from = 0;
    while (from <= paths.size()) {
      const std::size_t comma = std::min(paths.find(',', from), paths.size());
      const std::string one = paths.substr(from, comma - from);
      if (one.empty()) throw std::runtime_error("episodes '" + paths + "': an empty path in the comma-separated list");
      const std::vector<sim::Episode> some = episodes_of(one);
      all->insert(all->end(), some.begin(), some.end());
      from = comma + 1;
    }
    return std::shared_ptr<const std::vector<sim::Episode>>(all);
  });
}

}  // namespace fn::actors
