// The plain appearance of a generated house: the same rooms, furniture and
// decorations (so the same navigation grid and the same NRNS episodes), with
// every surface a flat colour, no texture and no pattern. Walls take one muted
// colour per house, floors and ceilings others; decorations (posters,
// pictures, windows, rugs, books) a shade of their wall's colour, so only
// faint outlines remain; furniture keeps its hue, flattened. Keypoint
// matchers find a few corners where the procedural houses offer hundreds:
// an appearance the agents were never trained on.
#include "house_style.hpp"

#include <algorithm>
#include <vector>

#include "rng.hpp"

namespace fn::sim::detail {

void make_plain(Scene& scene, std::uint64_t seed) {
  Rng rng(seed ^ 0x5eed91a1eULL);
  auto muted = [&](float base, float spread) {  // draws in a fixed order (not as constructor arguments)
    const float grey = base + rng.uniform(-spread, spread);
    Eigen::Vector3f c;
    for (int i = 0; i < 3; ++i) c[i] = grey + rng.uniform(-0.03f, 0.03f);
    return c;
  };
  const Eigen::Vector3f wall = muted(0.78f, 0.06f);
  const Eigen::Vector3f floor = muted(0.55f, 0.1f);
  const Eigen::Vector3f ceiling = muted(0.88f, 0.03f);
  // A material's role is that of the first mesh drawn with it.
  std::vector<int> kind(scene.materials.size(), -1);
  for (const Mesh& m : scene.meshes)
    if (m.material >= 0 && std::size_t(m.material) < kind.size() && kind[std::size_t(m.material)] < 0)
      kind[std::size_t(m.material)] = int(m.kind);
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    Material& m = scene.materials[i];
    const auto k = static_cast<SurfaceKind>(std::max(0, kind[i]));
    if (k == SurfaceKind::Wall) m.albedo = wall;
    else if (k == SurfaceKind::Floor) m.albedo = floor;
    else if (k == SurfaceKind::Ceiling) m.albedo = ceiling;
    else if (k == SurfaceKind::Decoration) m.albedo = wall * rng.uniform(0.9f, 0.97f);
    else m.albedo = 0.5f * (m.albedo + m.secondary);  // furniture and the rest: its own mean colour, flat
    m.secondary = m.albedo;
    m.pattern = Material::Pattern::Solid;
    m.texture = -1;
  }
  scene.textures.clear();
}

}  // namespace fn::sim::detail
