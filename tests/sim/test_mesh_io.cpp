// glTF/GLB and OBJ: export and load back through assimp; Habitat's frame for
// Z-up files; corrupt files give errors that name the file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/mesh_builder.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"

using namespace fn::sim;

namespace {
std::string tmp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "feudalnav_mesh_io_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
std::string data(const std::string& name) { return std::string(FEUDALNAV_TEST_DATA) + "/" + name; }

void expect_same_bounds(const Scene& a, const Scene& b, float tol) {
  Eigen::Vector3f alo, ahi, blo, bhi;
  a.bounds(alo, ahi);
  b.bounds(blo, bhi);
  EXPECT_TRUE(alo.isApprox(blo, tol) || (alo - blo).norm() < tol) << alo.transpose() << " vs " << blo.transpose();
  EXPECT_TRUE((ahi - bhi).norm() < tol) << ahi.transpose() << " vs " << bhi.transpose();
}

void expect_error_naming(const std::string& path, const std::string& what) {
  try {
    load_scene(path);
    FAIL() << path << " loaded without error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}
}  // namespace

TEST(MeshIo, GlbRoundTripOfAHouse) {
  const Scene house = generate_house(split_seed("test", 1));
  const std::string path = tmp_path("house.glb");
  export_glb(house, path);
  const Scene back = load_mesh_file(path);  // ours: Y-up, no rotation
  EXPECT_EQ(back.triangle_count(), house.triangle_count());
  expect_same_bounds(house, back, 1e-4f);
  EXPECT_EQ(back.rooms.size(), house.rooms.size());
  int floors = 0, textured = 0;
  for (const Mesh& m : back.meshes) floors += m.kind == SurfaceKind::Floor;
  for (const Material& m : back.materials) textured += m.texture >= 0;
  EXPECT_EQ(floors, static_cast<int>(house.rooms.size()));
  EXPECT_GT(textured, 10);  // posters and baked procedural materials came back as images
}

TEST(MeshIo, GlbRoundTripRendersTheSameDepth) {
  Mesh m;
  add_box(m, {-1, 0, -4}, {1, 2, -3});
  const Scene s = single_mesh_scene(m);
  const std::string path = tmp_path("box.glb");
  export_glb(s, path);
  auto back = load_scene(path);
  CameraConfig cfg{64, 48};
  const auto d0 = Renderer(std::make_shared<RayScene>(std::make_shared<Scene>(s)), cfg).render(Pose{}).depth;
  const auto d1 = Renderer(std::make_shared<RayScene>(back), cfg).render(Pose{}).depth;
  for (std::size_t i = 0; i < d0.size(); ++i) ASSERT_NEAR(d0[i], d1[i], 1e-4f);
}

TEST(MeshIo, ObjRoundTrip) {
  const Scene house = generate_house(split_seed("test", 2));
  const std::string path = tmp_path("house.obj");
  export_obj(house, path);
  EXPECT_TRUE(std::filesystem::exists(tmp_path("house.mtl")));
  const Scene back = load_mesh_file(path);
  EXPECT_EQ(back.triangle_count(), house.triangle_count());
  expect_same_bounds(house, back, 1e-3f);
}

// A minimal binary glTF: one triangle with the given vertices (file frame).
static void write_triangle_glb(const std::string& path, const std::array<float, 9>& v) {
  std::string bin(reinterpret_cast<const char*>(v.data()), 36);
  const std::uint32_t idx[3] = {0, 1, 2};
  bin.append(reinterpret_cast<const char*>(idx), 12);
  std::string js =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"name":"tri","primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
      R"("min":[-10,-10,-10],"max":[10,10,10]},{"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12}],)"
      R"("buffers":[{"byteLength":48}]})";
  while (js.size() % 4) js.push_back(' ');
  auto u32 = [](std::string& out, std::uint32_t x) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((x >> (8 * k)) & 0xff));
  };
  std::string out = "glTF";
  u32(out, 2);
  u32(out, static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + bin.size()));
  u32(out, static_cast<std::uint32_t>(js.size()));
  out += "JSON" + js;
  u32(out, static_cast<std::uint32_t>(bin.size()));
  out += std::string("BIN\0", 4) + bin;
  std::ofstream(path, std::ios::binary) << out;
}

TEST(MeshIo, GlbLoadsInHabitatFrame) {
  // habitat-sim's frame for a ".glb" stage: up = file +Z, front = file +Y, i.e. (x, y, z) -> (x, z, -y).
  // File vertices: origin, (1, 3, 0) (3 m "forward"), (0, 0, 2) (2 m "up").
  const std::string path = tmp_path("zup_triangle.glb");
  write_triangle_glb(path, {0, 0, 0, 1, 3, 0, 0, 0, 2});
  const Scene s = load_mesh_file(path);
  Eigen::Vector3f lo, hi;
  s.bounds(lo, hi);
  EXPECT_NEAR(hi.y(), 2.0f, 1e-6f);  // file +Z is up
  EXPECT_NEAR(lo.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(lo.z(), -3.0f, 1e-6f);  // file +Y is Habitat's front, -Z
  EXPECT_NEAR(hi.z(), 0.0f, 1e-6f);
  EXPECT_NEAR(hi.x(), 1.0f, 1e-6f);  // x unchanged: no extra turn about Y
  const Scene raw = load_mesh_file(path, MeshUp::YUp);
  raw.bounds(lo, hi);
  EXPECT_NEAR(hi.z(), 2.0f, 1e-6f);
  EXPECT_NEAR(hi.y(), 3.0f, 1e-6f);
}

TEST(MeshIo, GltfKeepsItsFrameLikeHabitat) {
  // habitat-sim rotates only names ending in ".glb"; a .gltf keeps the identity frame.
  const Scene s = load_mesh_file(data("zup_triangle.gltf"));
  Eigen::Vector3f lo, hi;
  s.bounds(lo, hi);
  EXPECT_NEAR(hi.z(), 2.0f, 1e-6f);
  EXPECT_NEAR(hi.y(), 0.0f, 1e-6f);
  // Forcing Z-up gives the .glb rotation: the apex 2 m along file +Z is 2 m up.
  const Scene rot = load_mesh_file(data("zup_triangle.gltf"), MeshUp::ZUp);
  rot.bounds(lo, hi);
  EXPECT_NEAR(hi.y(), 2.0f, 1e-6f);
  EXPECT_NEAR(lo.z(), 0.0f, 1e-6f);
  EXPECT_NEAR(hi.z(), 0.0f, 1e-6f);
}

TEST(MeshIo, CorruptFilesGiveClearErrors) {
  expect_error_naming(data("truncated.glb"), "truncated GLB");
  expect_error_naming(data("not_a_glb.glb"), "not a GLB");
  expect_error_naming(data("missing.glb"), "no such file");
  // A real export cut in half.
  Mesh m;
  add_box(m, {0, 0, 0}, {1, 1, 1});
  const std::string full = tmp_path("cut.glb");
  export_glb(single_mesh_scene(m), full);
  std::string bytes;
  {
    std::ifstream in(full, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  {
    std::ofstream out(full, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  expect_error_naming(full, "truncated GLB");
  const std::string junk = tmp_path("junk.obj");
  {
    std::ofstream out(junk);
    out << "this is not\nan obj file at all\n";
  }
  expect_error_naming(junk, junk);
  // Finite but huge vertices reached Embree, whose ray assertion aborted the process.
  const std::string far = tmp_path("far.obj");
  {
    std::ofstream out(far);
    out << "v 0 0 0\nv 1 0 0\nv 0 1e30 0\nf 1 2 3\n";
  }
  expect_error_naming(far, "beyond 1e5 m");
}

TEST(MeshIo, AMaterialStatementBeforeAnyNewmtlIsRefusedNotACrash) {
  const std::string obj = tmp_path("early_map.obj"), mtl = tmp_path("early_map.mtl");
  std::ofstream(mtl) << "# a texture before its material\nmap_Kd wood.png\nnewmtl a\nKd 1 0 0\n";
  std::ofstream(obj) << "mtllib early_map.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
  try {
    load_scene(obj);
    FAIL() << obj << " loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(mtl + ": line 2: 'map_Kd' before any newmtl"), std::string::npos) << e.what();
  }
}

TEST(MeshIo, AMaterialLibraryThatIsSomeOtherFileIsRefusedWithoutEchoingItsContents) {
  // mtllib can name any file (../../etc/passwd); its first word must not reach the message.
  const std::string obj = tmp_path("passwd.obj"), other = tmp_path("passwd_like");
  std::ofstream(other) << "root:x:0:0:root:/root:/bin/bash\n";
  std::ofstream(obj) << "mtllib passwd_like\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  try {
    load_scene(obj);
    FAIL() << obj << " loaded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("root:x"), std::string::npos) << what;
    EXPECT_NE(what.find(other + ": line 1: a statement before any newmtl"), std::string::npos) << what;
  }
}

// A texture, material library or glTF buffer that is a FIFO was opened and read for ever.
TEST(MeshIo, FilesAMeshNamesThatAreNotRegularFilesNeverHang) {
  const std::string dir = tmp_path("fifo");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // A texture that is a FIFO counts as missing: the mesh loads with its material colour.
  std::ofstream(dir + "/tex.mtl") << "newmtl a\nKd 1 0 0\nmap_Kd pipe\n";
  std::ofstream(dir + "/tex.obj") << "mtllib tex.mtl\nv 0 0 0\nv 1 0 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n";
  const Scene textured = load_mesh_file(dir + "/tex.obj");
  EXPECT_TRUE(textured.textures.empty());
  // A material library or a glTF buffer that is one is refused, naming it.
  std::ofstream(dir + "/lib.obj") << "mtllib pipe\nv 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";
  expect_error_naming(dir + "/lib.obj", fifo + ": not a regular file");
  std::ifstream in(data("zup_triangle.gltf"));
  nlohmann::json g = nlohmann::json::parse(in);
  g["buffers"][0]["uri"] = "pipe";
  std::ofstream(dir + "/buffer.gltf") << g.dump();
  expect_error_naming(dir + "/buffer.gltf", fifo + ": not a regular file");
  g["buffers"][0]["uri"] = "/dev/zero";
  std::ofstream(dir + "/zero.gltf") << g.dump();
  expect_error_naming(dir + "/zero.gltf", "/dev/zero: not a regular file");
  expect_error_naming(fifo, fifo + ": not a regular file");
}

TEST(MeshIo, AFeudalNavExtraOfTheWrongTypeNamesTheFile) {
  std::ifstream in(data("zup_triangle.gltf"));
  nlohmann::json g = nlohmann::json::parse(in);
  g["asset"]["extras"] = {{"feudalnav_up", "y"}};
  g["meshes"][0]["extras"] = {{"kind", 5}};  // a number where a name is due
  const std::string path = tmp_path("bad_extra.gltf");
  std::ofstream(path) << g.dump();
  expect_error_naming(path, "has the wrong type");
}

TEST(MeshIo, ANodeHierarchyTooDeepForAssimpIsRefused) {
  // 20,000 nested nodes took assimp's stack; 300 already exceed the limit, and 200 load.
  auto gltf_with_depth = [](int depth) {
    nlohmann::json nodes = nlohmann::json::array();
    for (int i = 0; i < depth; ++i) {
      nlohmann::json node = {{"name", "n" + std::to_string(i)}};
      if (i + 1 < depth) node["children"] = {i + 1};
      nodes.push_back(node);
    }
    return nlohmann::json{{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", nodes}};
  };
  const std::string deep = tmp_path("deep.gltf");
  std::ofstream(deep) << gltf_with_depth(300).dump();
  expect_error_naming(deep, "node hierarchy deeper than 256 levels");
  const std::string fine = tmp_path("fine.gltf");
  std::ofstream(fine) << gltf_with_depth(200).dump();
  try {
    load_scene(fine);
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find("deeper than"), std::string::npos) << e.what();  // no mesh in it is another matter
  }
}
