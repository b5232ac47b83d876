// Quad and box primitives with metre UVs.
#include "feudalnav/sim/mesh_builder.hpp"

namespace fn::sim {

void add_quad_uv(Mesh& mesh, const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
                 const Eigen::Vector3f& p3, const Eigen::Vector2f& t0, const Eigen::Vector2f& t1,
                 const Eigen::Vector2f& t2, const Eigen::Vector2f& t3) {
  // Keep UVs one-per-position even if the mesh had none so far.
  if (mesh.uvs.size() != mesh.positions.size()) mesh.uvs.resize(mesh.positions.size(), Eigen::Vector2f::Zero());
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {p0, p1, p2, p3});
  mesh.uvs.insert(mesh.uvs.end(), {t0, t1, t2, t3});
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void add_quad(Mesh& mesh, const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
              const Eigen::Vector3f& p3, const Eigen::Vector2f& o) {
  const float w = (p1 - p0).norm(), h = (p3 - p0).norm();
  add_quad_uv(mesh, p0, p1, p2, p3, o, o + Eigen::Vector2f(w, 0), o + Eigen::Vector2f(w, h), o + Eigen::Vector2f(0, h));
}

void add_box(Mesh& mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b, bool bottom) {
  using V = Eigen::Vector3f;
  using T = Eigen::Vector2f;
  // Each face counter-clockwise seen from outside. UVs are world-aligned
  // (u along x or z, v = -y on the sides) so patterns run on across boxes.
  const float x0 = a.x(), y0 = a.y(), z0 = a.z(), x1 = b.x(), y1 = b.y(), z1 = b.z();
  add_quad_uv(mesh, V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1), T(x0, -y0), T(x1, -y0), T(x1, -y1),
              T(x0, -y1));  // +z
  add_quad_uv(mesh, V(x1, y0, z0), V(x0, y0, z0), V(x0, y1, z0), V(x1, y1, z0), T(-x1, -y0), T(-x0, -y0),
              T(-x0, -y1), T(-x1, -y1));  // -z
  add_quad_uv(mesh, V(x1, y0, z1), V(x1, y0, z0), V(x1, y1, z0), V(x1, y1, z1), T(-z1, -y0), T(-z0, -y0),
              T(-z0, -y1), T(-z1, -y1));  // +x
  add_quad_uv(mesh, V(x0, y0, z0), V(x0, y0, z1), V(x0, y1, z1), V(x0, y1, z0), T(z0, -y0), T(z1, -y0), T(z1, -y1),
              T(z0, -y1));  // -x
  add_quad_uv(mesh, V(x0, y1, z1), V(x1, y1, z1), V(x1, y1, z0), V(x0, y1, z0), T(x0, z1), T(x1, z1), T(x1, z0),
              T(x0, z0));  // +y
  if (bottom)
    add_quad_uv(mesh, V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1), T(x0, z0), T(x1, z0), T(x1, z1),
                T(x0, z1));  // -y
}

Scene single_mesh_scene(Mesh mesh, Material material) {
  Scene s;
  s.name = mesh.name.empty() ? "scene" : mesh.name;
  mesh.material = 0;
  s.meshes.push_back(std::move(mesh));
  s.materials.push_back(std::move(material));
  return s;
}

}  // namespace fn::sim
