// The scene: triangle geometry with materials, in Habitat's convention
// (metres, Y up, the floor of the ground storey near y = 0).
// Everything that makes a world (procedural houses, mesh files, occupancy maps)
// produces a Scene; everything that uses one (renderer, navigation grid, export)
// reads it. A Scene is immutable once built and shared read-only.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace fn::sim {

/// An RGB8 image texture, row-major, origin top-left.
struct Texture {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes
};

/// Surface appearance. A material is either an image texture (texture >= 0,
/// looked up with the mesh's UVs) or a procedural pattern on top of `albedo`.
struct Material {
  enum class Pattern : std::uint8_t { Solid, Checker, Stripes, Noise, Wood, Tiles };
  std::string name;
  Eigen::Vector3f albedo{0.7f, 0.7f, 0.7f};     ///< linear-ish RGB in [0,1]
  Eigen::Vector3f secondary{0.5f, 0.5f, 0.5f};  ///< second colour of a pattern
  Pattern pattern = Pattern::Solid;
  float pattern_scale = 1.0f;  ///< pattern cells per UV unit (UVs are in metres for generated geometry)
  int texture = -1;            ///< index into Scene::textures, or -1
};

/// What a piece of geometry is, for navigation and statistics.
enum class SurfaceKind : std::uint8_t { Floor, Wall, Ceiling, Furniture, Decoration, Other };

/// A triangle mesh with one material.
struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector2f> uvs;  ///< empty, or one per position
  std::vector<std::uint32_t> indices;  ///< 3 per triangle
  int material = 0;
  SurfaceKind kind = SurfaceKind::Other;
  int room = -1;  ///< room id for generated houses, -1 when unknown
};

/// A room of a generated house (axis-aligned footprint), for statistics and
/// episode/benchmark bookkeeping. Empty for scenes loaded from files.
struct Room {
  std::string type;  ///< "bedroom", "kitchen", ...
  Eigen::Vector2f min_xz{0, 0};
  Eigen::Vector2f max_xz{0, 0};
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Room> rooms;

  /// Axis-aligned bounds of all positions; min > max for an empty scene.
  void bounds(Eigen::Vector3f& min, Eigen::Vector3f& max) const;
  std::size_t triangle_count() const;
};

}  // namespace fn::sim
