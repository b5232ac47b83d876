// Renderer: camera geometry, Habitat conventions, depth accuracy and range rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "feudalnav/sim/mesh_builder.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/scene_query.hpp"

using namespace fn::sim;

namespace {
constexpr float kPi = 3.14159265358979f;

// A wall facing +Z at z = -d, 40 m wide, 0..20 m high.
std::shared_ptr<RayScene> wall_scene(float d, Material mat = {}) {
  Mesh m;
  add_quad(m, {-20, -5, -d}, {20, -5, -d}, {20, 20, -d}, {-20, 20, -d});
  return std::make_shared<RayScene>(std::make_shared<Scene>(single_mesh_scene(std::move(m), mat)));
}
}  // namespace

TEST(Render, DepthOfKnownPlaneWithinOneMillimetre) {
  auto rs = wall_scene(3.0f);
  Renderer r(rs);  // 640x480, 120 deg
  const RgbdFrame f = r.render(Pose{});
  ASSERT_EQ(f.depth.size(), 640u * 480u);
  // z-depth is the same on every pixel of a fronto-parallel plane, centre and corners alike.
  for (std::size_t i = 0; i < f.depth.size(); ++i) ASSERT_NEAR(f.depth[i], 3.0f, 1e-3f) << "pixel " << i;
}

TEST(Render, DepthOfTiltedFloorMatchesAnalytic) {
  // Floor at y = 0, camera 1.25 m up: the ray through row py hits at z-depth 1.25 / (-y_cam).
  Mesh m;
  add_quad(m, {-50, 0, 50}, {50, 0, 50}, {50, 0, -50}, {-50, 0, -50});
  auto rs = std::make_shared<RayScene>(std::make_shared<Scene>(single_mesh_scene(std::move(m))));
  CameraConfig cfg;
  cfg.max_depth = 100.0f;
  Renderer r(rs, cfg);
  const RgbdFrame f = r.render(Pose{});
  for (int py : {300, 360, 479}) {
    const float ycam = -(py + 0.5f - 240.0f) / r.focal_px();
    const float expect = 1.25f / -ycam;
    EXPECT_NEAR(f.depth[py * 640 + 17], expect, 1e-3f * std::max(1.0f, expect)) << "row " << py;
  }
}

TEST(Render, PointAtHorizontalFovEdgeLandsOnEdgePixel) {
  Renderer probe(wall_scene(10.0f));
  const float z = 2.0f;
  // A point exactly on the FOV's edge projects to the image border u = W (and u = 0 on the left).
  Eigen::Vector2f px;
  const float half = std::tan(60.0f * kPi / 180.0f);
  ASSERT_TRUE(probe.project(Pose{}, {z * half, 1.25f, -z}, px));
  EXPECT_NEAR(px.x(), 640.0f, 1e-3f);
  ASSERT_TRUE(probe.project(Pose{}, {-z * half, 1.25f, -z}, px));
  EXPECT_NEAR(px.x(), 0.0f, 1e-3f);

  // A thin pole just inside the right edge shows in the last column and not the one before.
  const float f = probe.focal_px();
  const float xc = z * (319.5f / f), hw = z * (0.2f / f);  // covers u in [639.3, 639.7]
  Mesh m;
  add_quad(m, {-20, -5, -10}, {20, -5, -10}, {20, 20, -10}, {-20, 20, -10});
  // Zero-thickness strips facing the camera: a box's sides would widen a pole seen this obliquely.
  add_quad(m, {xc - hw, 0, -z}, {xc + hw, 0, -z}, {xc + hw, 3, -z}, {xc - hw, 3, -z});
  add_quad(m, {-xc - hw, 0, -z}, {-xc + hw, 0, -z}, {-xc + hw, 3, -z}, {-xc - hw, 3, -z});  // mirror at the left edge
  Renderer r(std::make_shared<RayScene>(std::make_shared<Scene>(single_mesh_scene(std::move(m)))));
  const RgbdFrame fr = r.render(Pose{});
  const int row = 240;
  EXPECT_LT(fr.depth[row * 640 + 639], 2.1f);
  EXPECT_NEAR(fr.depth[row * 640 + 638], 10.0f, 1e-3f);
  EXPECT_LT(fr.depth[row * 640 + 0], 2.1f);
  EXPECT_NEAR(fr.depth[row * 640 + 1], 10.0f, 1e-3f);
}

TEST(Render, YawPlus90LooksTowardMinusX) {
  EXPECT_NEAR(yaw_forward(kPi / 2).x(), -1.0f, 1e-6f);
  const Eigen::Vector4f q = yaw_to_quaternion(kPi / 2);
  EXPECT_NEAR(q.y(), std::sin(kPi / 4), 1e-6f);
  EXPECT_NEAR(q.w(), std::cos(kPi / 4), 1e-6f);
  EXPECT_NEAR(quaternion_to_yaw(q), kPi / 2, 1e-5f);
  EXPECT_NEAR(quaternion_to_yaw(yaw_to_quaternion(-2.5f)), -2.5f, 1e-5f);

  // Only a box at x = -3: at yaw +90 the centre ray hits it; at yaw 0 and -90 it does not.
  Mesh m;
  add_box(m, {-3.5f, 0, -0.5f}, {-3.0f, 3, 0.5f});
  Renderer r(std::make_shared<RayScene>(std::make_shared<Scene>(single_mesh_scene(std::move(m)))),
             CameraConfig{64, 48});
  const auto centre = [&](float yaw) { return r.render(Pose{{0, 0, 0}, yaw}).depth[24 * 64 + 32]; };
  EXPECT_NEAR(centre(kPi / 2), 3.0f, 1e-3f);
  EXPECT_FLOAT_EQ(centre(0.0f), 10.0f);  // nothing hit: clamped to max_depth
  EXPECT_FLOAT_EQ(centre(-kPi / 2), 10.0f);
}

TEST(Render, DepthRangeClampOrZero) {
  auto rs = wall_scene(12.0f);
  CameraConfig clamp;
  clamp.width = 32;
  clamp.height = 24;
  CameraConfig zero = clamp;
  zero.zero_out_of_range = true;
  EXPECT_FLOAT_EQ(Renderer(rs, clamp).render(Pose{}).depth[0], 10.0f);
  EXPECT_FLOAT_EQ(Renderer(rs, zero).render(Pose{}).depth[0], 0.0f);
  std::vector<float> d;
  Renderer(rs, zero).render_depth(Pose{}, d);
  EXPECT_FLOAT_EQ(d[5], 0.0f);
}

TEST(Render, TexturedLitAndNotFlat) {
  Material m;
  m.pattern = Material::Pattern::Checker;
  m.albedo = {0.9f, 0.9f, 0.9f};
  m.secondary = {0.1f, 0.1f, 0.1f};
  m.pattern_scale = 2.0f;
  Renderer r(wall_scene(2.0f, m), CameraConfig{128, 96});
  const RgbdFrame f = r.render(Pose{});
  int lo = 255, hi = 0;
  for (auto v : f.rgb) {
    lo = std::min<int>(lo, v);
    hi = std::max<int>(hi, v);
  }
  EXPECT_GT(hi - lo, 100);
}

TEST(Render, ImageTextureIsSampledWithUvs) {
  Scene s;
  Texture t;
  t.width = 2;
  t.height = 1;
  t.rgb = {255, 0, 0, 0, 0, 255};  // left red, right blue
  s.textures.push_back(t);
  Material mat;
  mat.albedo = {1, 1, 1};
  mat.texture = 0;
  s.materials.push_back(mat);
  Mesh m;
  add_quad_uv(m, {-2, -2, -1}, {2, -2, -1}, {2, 4, -1}, {-2, 4, -1}, {0.001f, 1}, {0.999f, 1}, {0.999f, 0}, {0.001f, 0});
  s.meshes.push_back(m);
  Renderer r(std::make_shared<RayScene>(std::make_shared<Scene>(s)), CameraConfig{64, 48, 60.0f});
  const RgbdFrame f = r.render(Pose{});
  const auto* left = &f.rgb[(24 * 64 + 8) * 3];
  const auto* right = &f.rgb[(24 * 64 + 56) * 3];
  EXPECT_GT(left[0], left[2]);
  EXPECT_GT(right[2], right[0]);
}

TEST(Render, ConcurrentRendersAreIdentical) {
  Material m;
  m.pattern = Material::Pattern::Wood;
  Renderer r(wall_scene(2.5f, m), CameraConfig{160, 120});
  const Pose p{{0.3f, 0, 0.1f}, 0.2f};
  const RgbdFrame ref = r.render(p);
  RgbdFrame a, b;
  std::thread ta([&] { for (int i = 0; i < 20; ++i) r.render(p, a); });
  std::thread tb([&] { for (int i = 0; i < 20; ++i) r.render(p, b); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.rgb, ref.rgb);
  EXPECT_EQ(b.rgb, ref.rgb);
  EXPECT_EQ(a.depth, ref.depth);
}

TEST(Render, RejectsBadConfig) {
  auto rs = wall_scene(2.0f);
  EXPECT_THROW(Renderer(rs, CameraConfig{0, 10}), std::invalid_argument);
  EXPECT_THROW(Renderer(rs, CameraConfig{10, 10, 180.0f}), std::invalid_argument);
}

TEST(RayScene, IntersectAndOccluded) {
  auto rs = wall_scene(4.0f);
  const RayHit h = rs->intersect({0, 1, 0}, {0, 0, -2});
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 4.0f, 1e-4f);  // metres
  EXPECT_NEAR(h.normal.z(), 1.0f, 1e-5f);
  EXPECT_EQ(h.mesh, 0);
  EXPECT_TRUE(rs->occluded({0, 1, 0}, {0, 0, -5}, 0.0f, 1.0f));   // segment to z = -5 crosses the wall
  EXPECT_FALSE(rs->occluded({0, 1, 0}, {0, 0, -3}, 0.0f, 1.0f));  // stops short of it
  EXPECT_FALSE(rs->intersect({0, 1, 0}, {0, 0, 1}).hit);
}

// The AVX2 shading paths (one-mesh tiles, object edges on two triangles, edges
// on more) must give exactly the bytes of the scalar reference shader, on a real
// house: at the paper's camera, at an odd size (partial tiles take the scalar
// path), with the "no return" depth rule, and from outside the house (misses).
TEST(Render, SimdShadingMatchesScalarReferenceBitForBit) {
  const auto rs = std::make_shared<RayScene>(load_scene("gen:test/0"));
  std::vector<Pose> poses;
  for (const Room& room : rs->scene().rooms) {
    const Eigen::Vector2f c = 0.5f * (room.min_xz + room.max_xz);
    if (auto p = free_spot_near(*rs, {c.x(), 0, c.y()})) poses.push_back({*p, 0.3f + 1.9f * static_cast<float>(poses.size())});
  }
  ASSERT_GE(poses.size(), 3u);
  Eigen::Vector3f lo, hi;
  rs->scene().bounds(lo, hi);
  poses.push_back({Eigen::Vector3f(0.5f * (lo.x() + hi.x()), 0.0f, hi.z() + 4.0f), 0.0f});

  CameraConfig paper, odd, near;
  odd.width = 130;
  odd.height = 97;
  near.max_depth = 3.0f;
  near.zero_out_of_range = true;
  for (const CameraConfig& cam : {paper, odd, near}) {
    Renderer r(rs, cam);
    for (const Pose& p : poses) {
      ::unsetenv("FEUDALNAV_RENDER_SCALAR");
      const RgbdFrame simd = r.render(p);
      ::setenv("FEUDALNAV_RENDER_SCALAR", "1", 1);
      const RgbdFrame scalar = r.render(p);
      ::unsetenv("FEUDALNAV_RENDER_SCALAR");
      ASSERT_EQ(simd.rgb, scalar.rgb) << cam.width << "x" << cam.height << " at " << p.position.transpose();
      ASSERT_EQ(0, std::memcmp(simd.depth.data(), scalar.depth.data(), simd.depth.size() * sizeof(float)))
          << cam.width << "x" << cam.height << " at " << p.position.transpose();
    }
  }
}
