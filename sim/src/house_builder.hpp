// Internal to sim/: the pieces of the house generator. The layout (rooms and
// doors) is pure geometry; SceneBuilder turns boxes and quads into meshes
// grouped by (room, material, kind) so the scene has few, large meshes.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/scene.hpp"
#include "rng.hpp"

namespace fn::sim::detail {

struct RoomRect {
  float x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  std::string type;
  float area() const { return (x1 - x0) * (z1 - z0); }
};

/// An opening in the wall shared by rooms a and b. The wall lies on x = line
/// (along_z) or z = line; the opening spans [lo, hi] along the wall.
struct Door {
  int a = -1, b = -1;
  bool along_z = false;
  float line = 0, lo = 0, hi = 0;
};

struct Layout {
  std::vector<RoomRect> rooms;
  std::vector<Door> doors;
  float wall_height = 2.7f;
};

Layout make_layout(Rng& rng, const HouseConfig& cfg);

using Interval = std::pair<float, float>;
/// Side s of a room: 0 = wall at z0 (faces +z), 1 = z1 (faces -z), 2 = x0 (faces +x), 3 = x1 (faces -x).
/// Door openings on that side, sorted.
std::vector<Interval> door_intervals(const Layout& L, int room, int side);
/// Parts of that side on the house's outside (no neighbouring room), sorted.
std::vector<Interval> exterior_intervals(const Layout& L, int room, int side);
/// The side's extent along its wall: x range for sides 0/1, z range for 2/3.
Interval side_extent(const RoomRect& r, int side);
/// [lo, hi] minus `holes` (sorted, may overlap).
std::vector<Interval> subtract(Interval span, const std::vector<Interval>& holes);

class SceneBuilder {
 public:
  Scene scene;
  int material(const Material& m);  ///< dedups by name
  int texture(Texture t);
  Mesh& mesh(int room, int material, SurfaceKind kind);
  void box(int room, int material, SurfaceKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
           bool bottom = false);

 private:
  std::map<std::string, int> material_by_name_;
  std::map<std::tuple<int, int, int>, int> mesh_by_key_;
};

/// Footprints already taken in a room (furniture, door clearances), for placement.
struct Footprint {
  float x0, z0, x1, z1;
  bool overlaps(const Footprint& o, float gap = 0.0f) const {
    return x0 < o.x1 + gap && o.x0 < x1 + gap && z0 < o.z1 + gap && o.z0 < z1 + gap;
  }
};

/// Adds furniture and decorations of room `r`. `house_seed` seeds unique textures.
void furnish_room(SceneBuilder& b, Rng& rng, const Layout& layout, int r, const HouseConfig& cfg,
                  std::uint64_t house_seed);

}  // namespace fn::sim::detail
