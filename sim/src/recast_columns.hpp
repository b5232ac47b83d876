// A scene's columns as Recast's heightfield sees them: every triangle
// rasterised into solid voxel spans, as Habitat's navmesh build starts, so
// that what blocks does not depend on face winding or on the mesh being
// closed. Shared by NavGrid::build and find_floor_levels for
// WalkableSurface::Recast. Recast's headers stay in the .cpp.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "feudalnav/sim/navigation.hpp"

struct rcHeightfield;

namespace fn::sim {
class RayScene;
}

namespace fn::sim::detail {

/// The top of one solid span of a column.
struct SpanSurface {
  float y;        ///< standing height on the span, metres (refined by a ray to the exact surface)
  bool walkable;  ///< may be stood on: a walkable triangle on top and head room above (Recast's filters)
  bool covered;   ///< another span lies above it (a ceiling, or the storey above)
};

class RecastColumns {
 public:
  /// Rasterises every triangle of `rays`' scene over width x height cells of cfg.cell_size whose
  /// (0, 0) cell has its min corner at `origin` (x, z). A triangle may be stood on when it is within
  /// cfg.max_slope_deg of horizontal, whichever way it faces, and, in a scene with Floor meshes,
  /// belongs to one. Recast's low-hanging-obstacle and low-height filters then apply: steps and rugs
  /// within max_climb are walked onto, and a span without agent_height of head room is not walkable.
  RecastColumns(const RayScene& rays, const NavGridConfig& cfg, Eigen::Vector2f origin, int width, int height);
  ~RecastColumns();
  RecastColumns(const RecastColumns&) = delete;
  RecastColumns& operator=(const RecastColumns&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  /// The span tops of column (i, j), lowest first; empty where nothing was rasterised.
  void surfaces(int i, int j, std::vector<SpanSurface>& out) const;

 private:
  const RayScene& rays_;
  Eigen::Vector2f origin_;
  int width_, height_;
  float cs_, ch_, base_y_;
  std::unique_ptr<rcHeightfield, void (*)(rcHeightfield*)> hf_;
};

}  // namespace fn::sim::detail
