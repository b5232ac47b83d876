// NavGrid: the navigable area of a scene as a 2.5-D grid on the XZ plane
// (Habitat's convention: Y up), computed from the geometry with Embree rays or,
// by choice, from Recast's voxel heightfield (`WalkableSurface`).
//
// A cell (i along +X, j along +Z) is navigable when
//   1. a downward ray finds a walkable surface there (a Floor mesh; for scenes
//      without Floor meshes, any surface within `max_slope_deg` of horizontal),
//   2. nothing lies between `max_climb` and `agent_height` above that surface
//      (head room), and no ledge higher than `max_climb` separates it from a
//      neighbour, and
//   3. its centre is at least `agent_radius + cell_size / 2` from the centre of
//      every blocked cell (clearance; walls, furniture and other obstacles at
//      body height are found by vertical and horizontal rays).
// The grid has one walkable layer: the lowest floor, or, when `floor_level` is
// given, the walkable surface nearest that height within `floor_band` of it
// (one storey of a multi-storey scene; floors.hpp finds the storeys). Islands are the 4-connected components of
// navigable cells, with Habitat's island radius (largest distance from the
// island's centroid to the outermost corner of its cells).
// With WalkableSurface::Recast, steps 1 and 2 read Recast's heightfield instead:
// every triangle is rasterised into solid spans, so walls block whatever the
// winding of their faces and whether or not the mesh is closed; the ledge,
// clearance and island rules after that are the same.
// A built NavGrid is immutable; its const methods may be called from any
// number of threads (sample_navigable uses only the caller's generator).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace fn::sim {

class RayScene;  // raycast.hpp

/// Where a grid's walkable surfaces and obstacles come from.
enum class WalkableSurface : std::uint8_t {
  /// Embree rays (the default, which every bundled episode set was made with): downward rays for
  /// floors, horizontal rays for walls. Reads face winding: a mesh whose wall faces point into
  /// the solid loses its corridors (topdown --check warns).
  Rays,
  /// Recast's heightfield, as Habitat's navmesh is built: every triangle rasterised into solid
  /// voxel spans of cell_size x recast_cell_height, whatever its winding and whether or not the
  /// mesh is closed; a surface within max_slope_deg of horizontal, facing up or down, may be stood
  /// on. Islands of fewer than recast_min_region cells are dropped (Habitat's region_min_size 20).
  Recast,
};

/// "rays" or "recast".
const char* walkable_surface_name(WalkableSurface surface);
/// Parses "rays" or "recast"; throws std::invalid_argument naming the choices otherwise.
WalkableSurface parse_walkable_surface(const std::string& name);

struct NavGridConfig {
  float cell_size = 0.05f;     ///< metres per cell edge
  float agent_radius = 0.1f;   ///< Habitat's default agent radius
  float agent_height = 1.5f;   ///< head room required above the floor
  float max_climb = 0.2f;      ///< largest step between neighbouring cells
  float max_slope_deg = 45.0f; ///< walkable-surface test for scenes without Floor meshes (habitat-sim agentMaxSlope)
  std::optional<float> floor_level;  ///< pick the floor nearest this height (default: lowest)
  /// With floor_level: only surfaces within this height of it are stood on, so that
  /// other storeys are left out (they are at least agent_height + a slab away).
  float floor_band = 1.0f;
  /// Apply floor_band on a single-storey scene too, where floor_level is otherwise left unset and
  /// each column's lowest walkable surface with head room is stood on (floors.hpp, floor_config).
  /// With a band of 0.2 m (the max climb) only the walking surface is kept: furniture tops and
  /// raised terraces are left out (`--floor-band`, ImageGoalSim's `floor_band`).
  bool band_every_storey = false;
  WalkableSurface surface = WalkableSurface::Rays;  ///< rays or Recast's heightfield
  float recast_cell_height = 0.05f;  ///< Recast: voxel height, metres (Habitat uses 0.2; floors are refined by a ray)
  int recast_min_region = 400;       ///< Recast: smallest island kept, cells (Habitat: region_min_size 20, squared)
};

/// What a cell is, for maps and statistics.
enum class CellState : std::uint8_t {
  Void = 0,       ///< no walkable surface found (outside the house)
  Blocked = 1,    ///< obstacle at body height, no head room, or a ledge
  NearObstacle = 2,  ///< free floor, but closer than the agent radius to an obstacle
  Navigable = 3,
};

class NavGrid {
 public:
  NavGrid() = default;

  /// Builds the grid from a scene's geometry. Throws std::runtime_error on a
  /// bad configuration or an empty scene.
  static NavGrid build(const RayScene& scene, const NavGridConfig& config = {});

  /// Builds a grid from explicit cells (tests, occupancy maps): `states` is
  /// width * height row-major (index j * width + i), `floor_y` likewise (or empty = all 0).
  static NavGrid from_cells(int width, int height, float cell_size, Eigen::Vector2f origin_xz,
                            std::vector<CellState> states, std::vector<float> floor_y = {},
                            const NavGridConfig& config = {});

  int width() const { return width_; }    ///< cells along +X
  int height() const { return height_; }  ///< cells along +Z
  float cell_size() const { return cell_; }
  /// World (x, z) of the min corner of cell (0, 0).
  Eigen::Vector2f origin() const { return origin_; }
  const NavGridConfig& config() const { return config_; }

  bool in_bounds(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  int index(int i, int j) const { return j * width_ + i; }
  /// Cell containing world (x, z); may be out of bounds.
  Eigen::Vector2i cell_of(float x, float z) const;
  /// World position of a cell centre, y = its floor height.
  Eigen::Vector3f cell_center(int i, int j) const;

  CellState state(int i, int j) const { return in_bounds(i, j) ? states_[index(i, j)] : CellState::Void; }
  bool navigable_cell(int i, int j) const { return state(i, j) == CellState::Navigable; }
  /// Floor height of a cell (meaningful where state != Void).
  float floor_y(int i, int j) const { return in_bounds(i, j) ? floor_y_[index(i, j)] : 0.0f; }

  /// True if world (x, z) lies in a navigable cell.
  bool is_navigable(float x, float z) const;
  bool is_navigable(const Eigen::Vector3f& p) const { return is_navigable(p.x(), p.z()); }
  /// Floor height under (x, z) (0 outside the grid).
  float floor_height(float x, float z) const;

  /// Island id (>= 0) of the cell containing (x, z), or -1 if not navigable.
  int island_of(float x, float z) const;
  int island_of_cell(int i, int j) const { return in_bounds(i, j) ? island_[index(i, j)] : -1; }
  int island_count() const { return static_cast<int>(island_radius_.size()); }
  /// Habitat's island radius: max 3-D distance from the island centroid to its outermost point (cell corners).
  float island_radius(int island) const;
  std::size_t island_cell_count(int island) const;
  std::size_t navigable_cell_count() const;

  /// The point itself (y set to the floor) if navigable, else the centre of the
  /// nearest navigable cell within `max_distance`, else nullopt.
  std::optional<Eigen::Vector3f> snap(const Eigen::Vector3f& p, float max_distance = 0.5f) const;

  /// A uniformly random navigable point (uniform over area) on an island whose
  /// radius is >= min_island_radius; nullopt if there is none.
  std::optional<Eigen::Vector3f> sample_navigable(std::mt19937_64& rng, float min_island_radius = 0.0f) const;

 private:
  void compute_islands();
  /// Steps 1 and 2 of build() with rays: floor heights, head room, and obstacles at body height.
  void mark_surfaces_by_rays(const RayScene& rays);

  NavGridConfig config_;
  int width_ = 0, height_ = 0;
  float cell_ = 0.05f;
  Eigen::Vector2f origin_{0, 0};
  std::vector<CellState> states_;
  std::vector<float> floor_y_;
  std::vector<int> island_;
  std::vector<float> island_radius_;
  std::vector<std::size_t> island_cells_;
};

}  // namespace fn::sim
