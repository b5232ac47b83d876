// Procedural houses: ranges, determinism, splits, and that furniture is real geometry.
#include <gtest/gtest.h>

#include <set>

#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_query.hpp"

using namespace fn::sim;

namespace {
float floor_area(const Scene& s) {
  float a = 0;
  for (const Room& r : s.rooms) a += (r.max_xz - r.min_xz).prod();
  return a;
}
}  // namespace

TEST(HouseGenerator, MeetsRoomAndAreaRangesOverManySeeds) {
  std::set<std::size_t> room_counts;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Scene s = generate_house(seed);
    ASSERT_GE(s.rooms.size(), 3u) << "seed " << seed;
    ASSERT_LE(s.rooms.size(), 10u) << "seed " << seed;
    const float a = floor_area(s);
    ASSERT_GE(a, 40.0f) << "seed " << seed;
    ASSERT_LE(a, 200.0f) << "seed " << seed;
    room_counts.insert(s.rooms.size());
    // Every mesh belongs to a room, and furniture, walls, floors exist.
    bool furniture = false, wall = false, floor = false, decoration = false;
    for (const Mesh& m : s.meshes) {
      ASSERT_GE(m.room, 0);
      ASSERT_LT(m.room, static_cast<int>(s.rooms.size()));
      furniture |= m.kind == SurfaceKind::Furniture;
      wall |= m.kind == SurfaceKind::Wall;
      floor |= m.kind == SurfaceKind::Floor;
      decoration |= m.kind == SurfaceKind::Decoration;
    }
    EXPECT_TRUE(furniture && wall && floor && decoration) << "seed " << seed;
    EXPECT_GT(s.textures.size(), 5u) << "posters/windows/rugs are image textures";
  }
  EXPECT_GE(room_counts.size(), 5u) << "room counts should vary";
}

TEST(HouseGenerator, SplitHousesMeetTheRangesToo) {
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < split_size("test"); ++i) seeds.push_back(split_seed("test", i));
  for (int i = 0; i < split_size("val"); ++i) seeds.push_back(split_seed("val", i));
  for (int i = 0; i < split_size("train"); i += 10) seeds.push_back(split_seed("train", i));
  for (auto seed : seeds) {
    const Scene s = generate_house(seed);
    EXPECT_GE(s.rooms.size(), 3u) << seed;
    EXPECT_LE(s.rooms.size(), 10u) << seed;
    EXPECT_GE(floor_area(s), 40.0f) << seed;
    EXPECT_LE(floor_area(s), 200.0f) << seed;
  }
}

TEST(HouseGenerator, DeterministicPerSeed) {
  const Scene a = generate_house(42), b = generate_house(42), c = generate_house(43);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
    EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
  }
  ASSERT_EQ(a.textures.size(), b.textures.size());
  EXPECT_EQ(a.textures[0].rgb, b.textures[0].rgb);
  EXPECT_NE(a.triangle_count(), c.triangle_count());
}

TEST(HouseGenerator, SplitsAreDisjointAndSized) {
  EXPECT_GE(split_size("train"), 100);
  EXPECT_EQ(split_size("test"), 14);
  EXPECT_GE(split_size("val"), 10);
  std::set<std::uint64_t> seeds;
  std::size_t total = 0;
  for (const auto& name : split_names())
    for (int i = 0; i < split_size(name) && !split_is_plain(name); ++i) {  // test-plain is the test houses restyled
      seeds.insert(split_seed(name, i));
      ++total;
    }
  EXPECT_EQ(seeds.size(), total);
  EXPECT_THROW(split_seed("test", 14), std::out_of_range);
  EXPECT_THROW(split_size("bogus"), std::invalid_argument);
  EXPECT_EQ(split_scene_specs("test").size(), 14u);
  EXPECT_EQ(split_scene_specs("test")[3], "gen:test/3");
}

// The plain appearance keeps every triangle (the same grid, the same episodes)
// and takes every texture and pattern away: the rendered view loses most of
// its edges, which is what a keypoint matcher feeds on.
TEST(HouseGenerator, ThePlainAppearanceKeepsTheGeometryAndLosesTheTexture) {
  EXPECT_EQ(split_size("test-plain"), split_size("test"));
  EXPECT_EQ(split_seed("test-plain", 5), split_seed("test", 5));
  EXPECT_TRUE(split_is_plain("test-plain"));
  EXPECT_FALSE(split_is_plain("test"));
  HouseConfig plain;
  plain.plain = true;
  const Scene a = generate_house(split_seed("test", 3)), b = generate_house(split_seed("test", 3), plain);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
  EXPECT_FALSE(a.textures.empty());
  EXPECT_TRUE(b.textures.empty());
  for (const Material& m : b.materials) {
    EXPECT_EQ(m.pattern, Material::Pattern::Solid) << m.name;
    EXPECT_EQ(m.texture, -1) << m.name;
  }
  auto edges = [](const Scene& s) {  // mean |horizontal step| of the rendered grey image
    Renderer r(std::make_shared<RayScene>(std::make_shared<Scene>(s)));
    Eigen::Vector3f lo, hi;
    s.bounds(lo, hi);
    const Eigen::Vector2f mid = 0.5f * (s.rooms[0].min_xz + s.rooms[0].max_xz);
    double sum = 0;
    long n = 0;
    for (float yaw : {0.0f, 1.6f, 3.2f, 4.8f}) {
      const RgbdFrame f = r.render(Pose{{mid.x(), 1.25f, mid.y()}, yaw});
      for (int y = 0; y < f.height; ++y)
        for (int x = 1; x < f.width; ++x) {
          const std::size_t i = (std::size_t(y) * std::size_t(f.width) + std::size_t(x)) * 3;
          for (int c = 0; c < 3; ++c) sum += std::abs(int(f.rgb[i + std::size_t(c)]) - int(f.rgb[i - 3 + std::size_t(c)]));
          ++n;
        }
    }
    return sum / double(n);
  };
  EXPECT_LT(edges(b), 0.5 * edges(a));
}

TEST(HouseGenerator, FurnitureBlocksRaysAndHouseHasFreeSpots) {
  const auto scene = std::make_shared<Scene>(generate_house(split_seed("test", 0)));
  RayScene rs(scene);
  // Rays cast down from just under the ceiling hit furniture tops somewhere (not only floor).
  int furniture_hits = 0, probes = 0;
  for (const Room& r : scene->rooms)
    for (float x = r.min_xz.x() + 0.2f; x < r.max_xz.x(); x += 0.3f)
      for (float z = r.min_xz.y() + 0.2f; z < r.max_xz.y(); z += 0.3f) {
        const RayHit h = rs.intersect({x, 2.2f, z}, {0, -1, 0});
        ++probes;
        if (h.hit && scene->meshes[h.mesh].kind == SurfaceKind::Furniture) ++furniture_hits;
      }
  EXPECT_GT(furniture_hits, probes / 20);
  EXPECT_LT(furniture_hits, probes / 2);
  EXPECT_TRUE(default_spot(rs).has_value());
}
