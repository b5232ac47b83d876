// What a vertical ray through one (x, z) column of a scene crosses, and the
// Recast-style rules on it: which surfaces may be stood on, where the agent
// stands, and whether it has head room there. Shared by NavGrid::build and
// find_floor_levels so that both read a column the same way.
#pragma once

#include <cmath>
#include <vector>

#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

struct ColumnHit {
  float y;
  bool walkable;  ///< may be stood on (a Floor mesh, or an up-facing surface when there are none)
  bool up;        ///< faces up within the max slope, whatever its kind (a rug, a threshold, a step)
};

class ColumnProbe {
 public:
  ColumnProbe(const RayScene& rays, const NavGridConfig& cfg) : rays_(rays), cfg_(cfg) {
    const Scene& scene = rays.scene();
    for (const Mesh& m : scene.meshes) has_floor_meshes_ |= (m.kind == SurfaceKind::Floor && !m.indices.empty());
    Eigen::Vector3f lo, hi;
    scene.bounds(lo, hi);
    top_ = hi.y() + 1.0f;
    min_ny_ = std::cos(cfg.max_slope_deg * 3.14159265f / 180.0f);
  }

  /// Every surface the downward ray through (x, z) crosses, highest first.
  void hits(float x, float z, std::vector<ColumnHit>& out) const {
    constexpr int kMaxHitsPerRay = 64;
    out.clear();
    const Eigen::Vector3f origin(x, top_, z), down(0, -1, 0);
    float t = 0.0f;
    for (int k = 0; k < kMaxHitsPerRay; ++k) {
      const RayHit h = rays_.intersect(origin, down, t);
      if (!h.hit) break;
      const Mesh& m = rays_.scene().meshes[static_cast<std::size_t>(h.mesh)];
      // Recast's rule: a surface is walkable when its own (winding) normal points up within the
      // max slope. A ceiling's underside or a table's bottom faces down and never is.
      const bool up = h.front_face && h.normal.y() >= min_ny_;
      const bool walkable = has_floor_meshes_ ? m.kind == SurfaceKind::Floor : up;
      out.push_back({top_ - h.t, walkable, up});
      t = h.t + 1e-4f;
    }
  }

  /// Where the agent stands on the floor at height fy: on top of the walkable
  /// things lying on it within max_climb (rugs, thresholds, a step).
  float stand_on(const std::vector<ColumnHit>& hits, float fy) const {
    float stand = fy;
    for (const ColumnHit& h : hits)
      if (h.y > stand && h.y - fy <= cfg_.max_climb + 1e-4f && h.walkable) stand = h.y;
    return stand;
  }

  /// Head room, as Recast's clearance: any surface above the standing height and
  /// below agent_height over it blocks, however close (a ceiling 0.1 m over a
  /// cabinet top too), except up-facing things within max_climb of the floor,
  /// which are walked over.
  bool head_blocked(const std::vector<ColumnHit>& hits, float fy) const {
    const float stand = stand_on(hits, fy);
    for (const ColumnHit& h : hits) {
      const float above = h.y - stand;
      if (!(above > 1e-3f && above < cfg_.agent_height)) continue;
      if (h.up && h.y - fy <= cfg_.max_climb + 1e-4f) continue;
      return true;
    }
    return false;
  }

  /// True when something lies above the head room at standing height `stand`
  /// (a ceiling or the floor of the storey above): the spot is indoors.
  static bool covered(const std::vector<ColumnHit>& hits, float stand, float agent_height) {
    return !hits.empty() && hits.front().y > stand + agent_height;
  }

 private:
  const RayScene& rays_;
  NavGridConfig cfg_;
  bool has_floor_meshes_ = false;
  float top_ = 0.0f;
  float min_ny_ = 0.0f;
};

}  // namespace fn::sim::detail
