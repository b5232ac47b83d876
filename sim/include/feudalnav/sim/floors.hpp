// The storeys of a scene. A multi-storey mesh has one NavGrid per storey (the
// grid has one walkable layer), so that episodes stay on one floor as NRNS's
// (start and goal within 0.35 m of height) and the agent never walks through
// a slab. Levels are found from the heights where an agent can stand with
// head room, weighted by area: a storey is a level with a ceiling over most of
// it; a roof, a terrace open to the sky or the tops of walls are levels but
// not floors. Tables and beds lie within agent_height of their floor and
// belong to it.
//
// Every part of the project that builds a grid for an episode (the simulator,
// gen-episodes, topdown, the episode drawer) picks it with floor_config, so an
// episode is always judged on the grid it was made on.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "feudalnav/sim/navigation.hpp"

namespace fn::sim {

class RayScene;  // raycast.hpp

/// One level where an agent can stand.
struct FloorLevel {
  float y = 0.0f;              ///< mean standing height over the level, metres
  float area_m2 = 0.0f;        ///< area where the agent stands with head room within 0.35 m of y
  float covered_share = 0.0f;  ///< share of that area with something above the head room (a ceiling)
  /// A storey of a building: most of it has a ceiling. Gibson and Matterport floors
  /// do; roofs, terraces open to the sky and wall tops do not.
  bool indoor() const { return covered_share >= 0.5f; }
};

/// Smallest area that makes a level (smaller ones are furniture tops or noise).
constexpr float kMinFloorLevelArea = 2.0f;

/// The levels of a scene, lowest first, at least `config.agent_height` apart
/// (the higher-area level of two closer ones wins and absorbs the other).
/// Columns are sampled every max(cell_size, 0.1) m.
std::vector<FloorLevel> find_floor_levels(const RayScene& scene, const NavGridConfig& config = {});

/// The levels that get episodes by default: the indoor ones, or the lowest level
/// when none is indoor (a scene without ceilings, such as an open terrain mesh).
std::vector<FloorLevel> default_floors(const std::vector<FloorLevel>& levels);

/// The grid configuration for the storey nearest height y: `base` unchanged (the
/// lowest floor of each column) when the scene has at most one indoor level and y
/// is nearest the lowest level, so single-storey scenes keep their one grid;
/// otherwise `base` with floor_level at that level.
NavGridConfig floor_config(const std::vector<FloorLevel>& levels, float y, const NavGridConfig& base = {});

/// The grids of one scene's storeys, built on first use. Thread-safe; references
/// returned stay valid for the object's lifetime.
class FloorGrids {
 public:
  explicit FloorGrids(std::shared_ptr<const RayScene> rays, const NavGridConfig& base = {});
  FloorGrids(const FloorGrids&) = delete;
  FloorGrids& operator=(const FloorGrids&) = delete;

  /// The scene's levels (computed on first use).
  const std::vector<FloorLevel>& levels() const;
  /// The grid of the storey nearest height y (see floor_config).
  const NavGrid& at(float y) const;
  /// The grid of the lowest storey (what is drawn or stood on when no height is given).
  const NavGrid& lowest() const;

 private:
  const std::vector<FloorLevel>& levels_locked() const;
  const NavGrid& grid_locked(const NavGridConfig& cfg) const;

  std::shared_ptr<const RayScene> rays_;
  NavGridConfig base_;
  mutable std::mutex mutex_;
  mutable bool have_levels_ = false;
  mutable std::vector<FloorLevel> levels_;
  /// Keyed by floor_level in millimetres (LONG_MIN = the lowest-floor grid).
  mutable std::map<long, std::unique_ptr<NavGrid>> grids_;
};

}  // namespace fn::sim
