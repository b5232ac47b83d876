// Free-spot search with a handful of Embree rays per candidate.
#include "feudalnav/sim/scene_query.hpp"

#include <cmath>

namespace fn::sim {

std::optional<Eigen::Vector3f> standing_spot(const RayScene& rs, const Eigen::Vector3f& p, float radius, float height) {
  // Look for the floor from just above p: starting higher would find table tops.
  const Eigen::Vector3f top(p.x(), p.y() + 0.25f, p.z());
  const RayHit floor = rs.intersect(top, {0, -1, 0}, 0.0f, 0.75f);
  if (!floor.hit || floor.normal.y() < 0.8f) return std::nullopt;
  const Eigen::Vector3f f = top + Eigen::Vector3f(0, -floor.t, 0);
  if (rs.occluded(f + Eigen::Vector3f(0, 0.02f, 0), {0, 1, 0}, 0.0f, height)) return std::nullopt;
  for (float y : {0.25f, 0.8f, 1.35f})
    for (int k = 0; k < 12; ++k) {
      const float a = k * 3.14159265f / 6;
      if (rs.occluded(f + Eigen::Vector3f(0, y, 0), {std::cos(a), 0, std::sin(a)}, 0.0f, radius)) return std::nullopt;
    }
  return f;
}

std::optional<Eigen::Vector3f> default_spot(const RayScene& rs) {
  const Scene& s = rs.scene();
  std::vector<Eigen::Vector3f> centres;
  Eigen::Vector3f lo, hi;
  s.bounds(lo, hi);
  const float floor_y = lo.y();
  centres.emplace_back(0.5f * (lo.x() + hi.x()), floor_y, 0.5f * (lo.z() + hi.z()));
  for (const Room& r : s.rooms)
    centres.emplace_back(0.5f * (r.min_xz.x() + r.max_xz.x()), floor_y, 0.5f * (r.min_xz.y() + r.max_xz.y()));
  for (const auto& c : centres)
    if (auto f = free_spot_near(rs, c)) return f;
  return std::nullopt;
}

std::optional<Eigen::Vector3f> free_spot_near(const RayScene& rs, const Eigen::Vector3f& c, float max_radius) {
  for (float rad = 0.0f; rad < max_radius; rad += 0.25f)
    for (int k = 0; k < (rad == 0.0f ? 1 : 16); ++k) {
      const float a = k * 3.14159265f / 8;
      if (auto f = standing_spot(rs, c + Eigen::Vector3f(rad * std::cos(a), 0, rad * std::sin(a)))) return f;
    }
  return std::nullopt;
}

}  // namespace fn::sim

#include <algorithm>
#include <vector>

namespace fn::sim {
float most_open_yaw(const RayScene& rs, const Eigen::Vector3f& p, float eye, int steps) {
  float best = 0.0f, best_d = -1.0f;
  const Eigen::Vector3f o = p + Eigen::Vector3f(0, eye, 0);
  for (int k = 0; k < steps; ++k) {
    const float yaw = k * 6.2831853f / steps;
    std::vector<float> d;
    for (int j = -3; j <= 3; ++j) {  // a fan of 7 rays across +-45 deg
      const float a = yaw + j * 0.13f;
      const RayHit h = rs.intersect(o, {-std::sin(a), 0, -std::cos(a)});
      d.push_back(h.hit ? h.t : 20.0f);
    }
    std::nth_element(d.begin(), d.begin() + 3, d.end());
    if (d[3] > best_d) {
      best_d = d[3];
      best = yaw;
    }
  }
  return best;
}
}  // namespace fn::sim
