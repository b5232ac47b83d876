// Small hand-built scenes for the navigation tests: floors, wall boxes, thin walls.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene.hpp"

namespace fn::sim::test {

inline void add_quad(Scene& s, SurfaceKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                     const Eigen::Vector3f& c, const Eigen::Vector3f& d) {
  Mesh m;
  m.name = "quad";
  m.kind = kind;
  m.positions = {a, b, c, d};
  m.indices = {0, 1, 2, 0, 2, 3};
  s.meshes.push_back(std::move(m));
}

inline void add_floor(Scene& s, float x0, float z0, float x1, float z1, float y = 0.0f) {
  add_quad(s, SurfaceKind::Floor, {x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0});
}

inline void add_box(Scene& s, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                    SurfaceKind kind = SurfaceKind::Wall) {
  Mesh m;
  m.name = "box";
  m.kind = kind;
  for (int k = 0; k < 8; ++k)
    m.positions.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  // Counter-clockwise seen from outside (glTF's front faces, as mesh_builder's boxes): the
  // navigation grid tells where a ray enters a solid from the winding.
  const std::uint32_t f[6][4] = {{4, 6, 2, 0}, {3, 7, 5, 1}, {1, 5, 4, 0}, {6, 7, 3, 2}, {2, 3, 1, 0}, {5, 7, 6, 4}};
  for (const auto& q : f) m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  s.meshes.push_back(std::move(m));
}

/// A wall box from (x0, z0) to (x1, z1), 0.1 m thick, 2.5 m high.
inline void add_wall(Scene& s, float x0, float z0, float x1, float z1, float thickness = 0.1f) {
  const float t = thickness / 2;
  add_box(s, {std::min(x0, x1) - t, 0.0f, std::min(z0, z1) - t}, {std::max(x0, x1) + t, 2.5f, std::max(z0, z1) + t});
}

/// A rectangular room [x0, x1] x [z0, z1] with walls on its border.
inline void add_room(Scene& s, float x0, float z0, float x1, float z1) {
  add_floor(s, x0, z0, x1, z1);
  add_wall(s, x0, z0, x1, z0);
  add_wall(s, x0, z1, x1, z1);
  add_wall(s, x0, z0, x0, z1);
  add_wall(s, x1, z0, x1, z1);
}

/// A slab: an outward-wound box, as a scan's floor or ceiling with thickness.
inline void add_slab(Scene& s, float x0, float z0, float x1, float z1, float y0, float y1) {
  add_box(s, {x0, y0, z0}, {x1, y1, z1});
}

/// Four walls 0.1 m thick on the border of [x0, x1] x [z0, z1], from y0 to y1.
inline void add_walls(Scene& s, float x0, float z0, float x1, float z1, float y0, float y1) {
  add_box(s, {x0, y0, z0}, {x1, y1, z0 + 0.1f});
  add_box(s, {x0, y0, z1 - 0.1f}, {x1, y1, z1});
  add_box(s, {x0, y0, z0}, {x0 + 0.1f, y1, z1});
  add_box(s, {x1 - 0.1f, y0, z0}, {x1, y1, z1});
}

/// Ground storey [0, 6] x [0, 5]; the upper storey (floor at 2.8 m) reaches on
/// to x = 9, over nothing; a roof on top (5.6 m, open to the sky).
inline std::shared_ptr<Scene> two_storeys() {
  auto s = std::make_shared<Scene>();
  s->name = "two_storeys";
  add_slab(*s, 0, 0, 6, 5, -0.2f, 0.0f);
  add_walls(*s, 0, 0, 6, 5, 0.0f, 2.6f);
  add_slab(*s, 0, 0, 9, 5, 2.6f, 2.8f);
  add_walls(*s, 0, 0, 9, 5, 2.8f, 5.4f);
  add_slab(*s, 0, 0, 9, 5, 5.4f, 5.6f);
  return s;
}

/// A 6 x 4 m room split at x = 3 by a wall, with an optional 1 m door at z in [1.5, 2.5].
inline std::shared_ptr<Scene> split_room(bool door) {
  auto s = std::make_shared<Scene>();
  s->name = door ? "split_room_door" : "split_room";
  add_room(*s, 0, 0, 6, 4);
  if (door) {
    add_wall(*s, 3, 0, 3, 1.5f);
    add_wall(*s, 3, 2.5f, 3, 4);
  } else {
    add_wall(*s, 3, 0, 3, 4);
  }
  return s;
}

/// An L-shaped corridor 1.2 m wide: leg A along +X (z in [0, 1.2], x in [0, 8]),
/// leg B along +Z (x in [6.8, 8], z in [0, 8]); the inner corner is (6.8, 1.2).
inline std::shared_ptr<Scene> l_corridor() {
  auto s = std::make_shared<Scene>();
  s->name = "l_corridor";
  add_floor(*s, -0.5f, -0.5f, 8.5f, 8.5f);
  add_box(*s, {-0.5f, 0, -0.5f}, {8.5f, 2.5f, 0.0f});   // south wall
  add_box(*s, {8.0f, 0, -0.5f}, {8.5f, 2.5f, 8.5f});    // east wall
  add_box(*s, {-0.5f, 0, -0.5f}, {0.0f, 2.5f, 8.5f});   // west wall
  add_box(*s, {-0.5f, 0, 8.0f}, {8.5f, 2.5f, 8.5f});    // north wall
  add_box(*s, {0.0f, 0, 1.2f}, {6.8f, 2.5f, 8.0f});     // the inner block
  return s;
}

/// A small house 10 x 8 m: four rooms and doors between them, a table.
inline std::shared_ptr<Scene> small_house() {
  auto s = std::make_shared<Scene>();
  s->name = "small_house";
  add_room(*s, 0, 0, 10, 8);
  // Interior wall x = 5 with a door at z in [2, 3]; z = 4 walls with doors.
  add_wall(*s, 5, 0, 5, 2);
  add_wall(*s, 5, 3, 5, 8);
  add_wall(*s, 0, 4, 1.5f, 4);
  add_wall(*s, 2.5f, 4, 5, 4);
  add_wall(*s, 5, 4, 7.5f, 4);
  add_wall(*s, 8.5f, 4, 10, 4);
  add_box(*s, {1.5f, 0, 1.0f}, {3.0f, 0.75f, 2.0f}, SurfaceKind::Furniture);  // a table
  add_box(*s, {6.0f, 0, 5.5f}, {8.0f, 0.5f, 7.5f}, SurfaceKind::Furniture);  // a bed
  return s;
}

struct Built {
  std::shared_ptr<Scene> scene;
  std::unique_ptr<RayScene> rays;
  NavGrid grid;
};

inline Built build(std::shared_ptr<Scene> s, const NavGridConfig& cfg = {}) {
  Built b;
  b.scene = s;
  b.rays = std::make_unique<RayScene>(s);
  b.grid = NavGrid::build(*b.rays, cfg);
  return b;
}

}  // namespace fn::sim::test
