// Scene helpers: bounds and triangle counts over all meshes.
#include "feudalnav/sim/scene.hpp"

#include <limits>

namespace fn::sim {

void Scene::bounds(Eigen::Vector3f& min, Eigen::Vector3f& max) const {
  min.setConstant(std::numeric_limits<float>::max());
  max.setConstant(std::numeric_limits<float>::lowest());
  for (const Mesh& m : meshes)
    for (const Eigen::Vector3f& p : m.positions) {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
    }
}

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.indices.size() / 3;
  return n;
}

}  // namespace fn::sim
