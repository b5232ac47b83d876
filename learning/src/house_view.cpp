#include "feudalnav/learning/house_view.hpp"

#include <stdexcept>

#include "feudalnav/sim/scene_io.hpp"

namespace fn::learning {

HouseView::HouseView(const std::string& scene_spec, int width, int height, double hfov_deg)
    : scene(sim::load_scene(scene_spec)), rays(std::make_shared<const sim::RayScene>(scene)), grid(sim::NavGrid::build(*rays)) {
  sim::CameraConfig cam;
  cam.width = width, cam.height = height, cam.hfov_deg = float(hfov_deg);
  renderer = std::make_unique<sim::Renderer>(rays, cam);
  for (int i = 1; i < grid.island_count(); ++i)
    if (grid.island_cell_count(i) > grid.island_cell_count(island)) island = i;
}

sim::AgentState HouseView::random_start(std::mt19937_64& rng) const {
  sim::AgentState s;
  for (int tries = 0; tries < 1000; ++tries)
    if (const auto p = grid.sample_navigable(rng, 1.5f); p && grid.island_of(p->x(), p->z()) == island) {
      s.position = *p;
      s.yaw = std::uniform_real_distribution<float>(-3.14159265f, 3.14159265f)(rng);
      return s;
    }
  throw std::runtime_error(scene->name + ": no navigable start on the house's largest island");
}

}  // namespace fn::learning
