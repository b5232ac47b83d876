#include "sim/sim_assets.hpp"

#include <filesystem>
#include <stdexcept>

#include "feudalnav/sim/scene_io.hpp"

namespace fn::actors {

std::shared_ptr<const SceneAssets> scene_assets(Resources& resources, const std::string& scene_spec,
                                                const sim::CameraConfig& camera) {
  const std::string key = "scene:" + scene_spec + ":" + std::to_string(camera.width) + "x" +
                          std::to_string(camera.height) + "@" + std::to_string(camera.hfov_deg) + "/" +
                          std::to_string(camera.sensor_height);
  return resources.get<SceneAssets>(key, [&] {
    auto assets = std::make_shared<SceneAssets>();
    assets->rays = std::make_shared<const sim::RayScene>(sim::load_scene(scene_spec));
    assets->renderer = std::make_unique<sim::Renderer>(assets->rays, camera);
    try {
      assets->grid = sim::NavGrid::build(*assets->rays);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(scene_spec + ": " + e.what());  // the file, not only the scene's name
    }
    return std::shared_ptr<const SceneAssets>(assets);
  });
}

std::shared_ptr<const std::vector<sim::Episode>> episode_list(Resources& resources, const std::string& path) {
  return resources.get<std::vector<sim::Episode>>("episodes:" + path, [&] {
    auto all = std::make_shared<std::vector<sim::Episode>>();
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
          if (i < cat.size()) all->push_back(cat[i]), any = true;
        if (!any) break;
      }
    } else {
      *all = sim::read_episodes(path);
    }
    if (all->empty()) throw std::runtime_error("no episodes in " + path);
    return std::shared_ptr<const std::vector<sim::Episode>>(all);
  });
}

}  // namespace fn::actors
