// RecastColumns: Recast's rasterisation and span filters over a scene.
#include "recast_columns.hpp"

#include <recastnavigation/Recast.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

namespace {

void free_heightfield(rcHeightfield* hf) { rcFreeHeightField(hf); }

/// Recast's walkable-triangle rule without its winding test: rcMarkWalkableTriangles takes the
/// normal from the vertex order, so a floor wound the other way could never be stood on.
unsigned char area_of(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, float min_ny,
                      bool may_stand) {
  const Eigen::Vector3f n = (b - a).cross(c - a);
  const float len = n.norm();
  if (!may_stand || !(len > 0.0f)) return RC_NULL_AREA;
  return std::abs(n.y()) / len >= min_ny ? RC_WALKABLE_AREA : RC_NULL_AREA;
}

}  // namespace

RecastColumns::RecastColumns(const RayScene& rays, const NavGridConfig& cfg, Eigen::Vector2f origin, int width,
                             int height)
    : rays_(rays), origin_(origin), width_(width), height_(height), cs_(cfg.cell_size), ch_(cfg.recast_cell_height),
      hf_(rcAllocHeightfield(), &free_heightfield) {
  const Scene& scene = rays.scene();
  if (!hf_) throw std::runtime_error("Recast: out of memory for the heightfield of scene '" + scene.name + "'");
  if (!(ch_ > 0.0f) || ch_ > 1.0f) throw std::runtime_error("NavGrid: recast_cell_height must be in (0, 1] m");
  Eigen::Vector3f lo, hi;
  scene.bounds(lo, hi);
  // Spans hold 13-bit heights: the scene must fit in 8191 voxels, less a voxel either side.
  const float tall = hi.y() - lo.y() + 2.0f * ch_;
  if (tall / ch_ > float((1 << RC_SPAN_HEIGHT_BITS) - 2))
    throw std::runtime_error("scene '" + scene.name + "' is " + std::to_string(hi.y() - lo.y()) +
                             " m tall: more than Recast's heightfield holds at " + std::to_string(ch_) +
                             " m voxels (a mis-scaled scene?)");
  base_y_ = lo.y() - ch_;
  const float bmin[3] = {origin.x(), base_y_, origin.y()};
  const float bmax[3] = {origin.x() + float(width) * cs_, hi.y() + ch_, origin.y() + float(height) * cs_};
  rcContext ctx(false);
  if (!rcCreateHeightfield(&ctx, *hf_, width, height, bmin, bmax, cs_, ch_))
    throw std::runtime_error("Recast: cannot make a " + std::to_string(width) + " x " + std::to_string(height) +
                             " heightfield for scene '" + scene.name + "'");
  bool has_floor_meshes = false;
  for (const Mesh& m : scene.meshes) has_floor_meshes |= (m.kind == SurfaceKind::Floor && !m.indices.empty());
  const float min_ny = std::cos(cfg.max_slope_deg * 3.14159265f / 180.0f);
  const int climb = static_cast<int>(std::floor(cfg.max_climb / ch_));
  const int head = static_cast<int>(std::ceil(cfg.agent_height / ch_));
  std::vector<float> verts;
  std::vector<int> tris;
  std::vector<unsigned char> areas;
  for (const Mesh& m : scene.meshes) {
    if (m.indices.size() < 3 || m.positions.empty()) continue;
    verts.resize(m.positions.size() * 3);
    for (std::size_t v = 0; v < m.positions.size(); ++v)
      for (int a = 0; a < 3; ++a) verts[v * 3 + std::size_t(a)] = m.positions[v][a];
    const std::size_t nt = m.indices.size() / 3;
    tris.assign(m.indices.begin(), m.indices.begin() + std::ptrdiff_t(nt * 3));
    areas.resize(nt);
    const bool may_stand = !has_floor_meshes || m.kind == SurfaceKind::Floor;
    for (std::size_t t = 0; t < nt; ++t)
      areas[t] = area_of(m.positions[m.indices[3 * t]], m.positions[m.indices[3 * t + 1]],
                         m.positions[m.indices[3 * t + 2]], min_ny, may_stand);
    if (!rcRasterizeTriangles(&ctx, verts.data(), int(m.positions.size()), tris.data(), areas.data(), int(nt), *hf_,
                              climb))
      throw std::runtime_error("Recast: rasterising mesh '" + m.name + "' of scene '" + scene.name + "' failed");
  }
  // Recast's filters as Habitat applies them, but the ledge filter: NavGrid's own ledge rule runs
  // on the one layer it keeps, the same rule as for rays.
  rcFilterLowHangingWalkableObstacles(&ctx, climb, *hf_);
  rcFilterWalkableLowHeightSpans(&ctx, head, *hf_);
}

RecastColumns::~RecastColumns() = default;

void RecastColumns::surfaces(int i, int j, std::vector<SpanSurface>& out) const {
  out.clear();
  if (i < 0 || j < 0 || i >= width_ || j >= height_) return;
  for (const rcSpan* s = hf_->spans[i + j * width_]; s; s = s->next) {
    const float top = base_y_ + float(s->smax) * ch_;
    // The span's top is the surface rounded up to a voxel; a short downward ray at the cell
    // centre finds the surface itself, so that heights (and the camera on them) do not move by
    // up to a voxel against the rays grid.
    float y = top;
    const Eigen::Vector3f from(origin_.x() + (float(i) + 0.5f) * cs_, top + 0.5f * ch_,
                               origin_.y() + (float(j) + 0.5f) * cs_);
    const RayHit h = rays_.intersect(from, Eigen::Vector3f(0, -1, 0), 0.0f, 2.5f * ch_);
    if (h.hit) y = from.y() - h.t;
    out.push_back({y, s->area != RC_NULL_AREA, s->next != nullptr});
  }
}

}  // namespace fn::sim::detail
