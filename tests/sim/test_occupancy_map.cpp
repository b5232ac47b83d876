// ROS map_server maps: frames, extrusion, round trip and corrupt inputs.
#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>

#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/occupancy_map.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_io.hpp"

using namespace fn::sim;

namespace {
std::string data(const std::string& name) { return std::string(FEUDALNAV_TEST_DATA) + "/" + name; }

/// Loading `yaml` fails with a message that contains `expected`.
void expect_refused(const std::string& yaml, const std::string& expected) {
  try {
    load_scene(yaml);
    ADD_FAILURE() << yaml << " loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(OccupancyMap, ReadsMapServerSemantics) {
  const OccupancyMap m = read_occupancy_map(data("small_map.yaml"));
  EXPECT_EQ(m.width, 20);
  EXPECT_EQ(m.height, 12);
  EXPECT_FLOAT_EQ(m.resolution, 0.25f);
  EXPECT_EQ(m.cells[0], 100);                // black border: occupied
  EXPECT_EQ(m.cells[5 * 20 + 5], 0);         // near-white: free
  EXPECT_EQ(m.cells[3 * 20 + 15], -1);       // 205 grey: unknown
}

TEST(OccupancyMap, ExtrudedWallsSitWhereTheMapSays) {
  auto scene = load_scene(data("small_map.yaml"));
  RayScene rs(scene);
  // Map centre (1.5, 3.5) in map x/y is Habitat (1.5, -3.5) in x/z.
  const Eigen::Vector3f c(1.5f, 1.0f, -3.5f);
  EXPECT_NEAR(rs.intersect(c, {1, 0, 0}).t, 2.25f, 1e-4f);   // wall at map x = 3.75
  EXPECT_NEAR(rs.intersect(c, {0, 0, -1}).t, 1.25f, 1e-4f);  // wall at map y = 4.75 -> z = -4.75
  EXPECT_NEAR(rs.intersect(c, {0, -1, 0}).t, 1.0f, 1e-5f);   // floor at y = 0
  EXPECT_NEAR(rs.intersect(c, {0, 1, 0}).t, 1.4f, 1e-5f);    // ceiling at the YAML's wall_height 2.4
  EXPECT_FALSE(rs.intersect({3.0f, 1.0f, -4.1f}, {0, -1, 0}).hit);  // unknown cells: no floor
}

TEST(OccupancyMap, WriteReadRoundTrip) {
  OccupancyMap m;
  m.width = 7;
  m.height = 5;
  m.resolution = 0.1f;
  m.origin_x = -0.3f;
  m.origin_y = 1.2f;
  m.cells.assign(35, 0);
  m.cells[3] = 100;
  m.cells[20] = -1;
  const auto dir = std::filesystem::temp_directory_path() / "feudalnav_map_test";
  std::filesystem::create_directories(dir);
  write_occupancy_map(m, (dir / "m.yaml").string());
  const OccupancyMap back = read_occupancy_map((dir / "m.yaml").string());
  EXPECT_EQ(back.cells, m.cells);
  EXPECT_FLOAT_EQ(back.resolution, 0.1f);
  EXPECT_FLOAT_EQ(back.origin_x, -0.3f);
  EXPECT_FLOAT_EQ(back.origin_y, 1.2f);
}

TEST(OccupancyMap, AnImageThatIsADeviceIsRefusedNotReadForEver) {
  const std::string yaml = ::testing::TempDir() + "/map_dev_zero.yaml";
  std::ofstream(yaml) << "image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  expect_refused(yaml, "/dev/zero: not a regular file");
}

TEST(OccupancyMap, AMapTooLargeToGridSaysHowLargeAndWhy) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream pgm(dir + "/vast.pgm");
    pgm << "P2\n10 10\n255\n";
    for (int i = 0; i < 100; ++i) pgm << "254 ";
  }
  std::ofstream(dir + "/vast.yaml") << "image: vast.pgm\nresolution: 100\norigin: [0, 0, 0]\n";
  const fn::sim::RayScene rays(load_scene(dir + "/vast.yaml"));
  try {
    fn::sim::NavGrid::build(rays);
    FAIL() << "a 1 km map was gridded at 5 cm";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("spans 1000"), std::string::npos) << m;
    EXPECT_NE(m.find("more than 64M"), std::string::npos) << m;
  }
}

// A 64 MB PGM took 6-20 s to read and extrude before anything said it was too large.
TEST(OccupancyMap, AnImageOfMoreThan64MPixelsIsRefusedFromItsHeader) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream pgm(dir + "/huge.pgm", std::ios::binary);
    pgm << "P5\n9000 8000\n255\n";
    pgm.seekp(9000LL * 8000 - 1, std::ios::cur);  // a sparse file: the pixels are all there
    pgm.put('\0');
  }
  std::ofstream(dir + "/huge.yaml") << "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  expect_refused(dir + "/huge.yaml", "huge.pgm: map image of 9000x8000 pixels, more than 64M");
}

TEST(OccupancyMap, AKeyOfTheWrongTypeIsNamedWithTheFile) {
  const std::string yaml = ::testing::TempDir() + "/map_mode_list.yaml";
  std::ofstream(yaml) << "image: small_map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: [trinary]\n";
  expect_refused(yaml, yaml + ": key 'mode' has a bad value");
}

TEST(OccupancyMap, AsciiPixelValuesBeyondMaxvalAreRefused) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/overflow.pgm") << "P2\n2 2\n255\n0 255\n99999999999 0\n";
  std::ofstream(dir + "/map_overflow.yaml") << "image: overflow.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  expect_refused(dir + "/map_overflow.yaml", "bad PGM pixel value '99999999999' at (0, 1): expected 0..255");
}

TEST(OccupancyMap, CorruptInputsNameTheFileAndTheProblem) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"map_no_resolution.yaml", "missing required key 'resolution'"},
      {"map_bad_header.yaml", "bad PGM header"},
      {"map_truncated.yaml", "truncated PGM"},
      {"map_huge_header.yaml", "map image of 99999x99999 pixels, more than 64M"},  // must not allocate 10 GB
      {"map_missing_image.yaml", "does_not_exist.pgm"},
      {"no_such_map.yaml", "no such file"},
      // Finite but absurd values once reached Embree and aborted on its ray assertion.
      {"map_wall_inf.yaml", "wall_height must be in (0, 100] metres"},
      {"map_wall_huge.yaml", "wall_height must be in (0, 100] metres"},
      {"map_origin_huge.yaml", "origin has a value beyond 1e5 m"},
  };
  for (const auto& [file, what] : cases) {
    try {
      load_scene(data(file));
      FAIL() << file << " loaded";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
      EXPECT_TRUE(msg.find(file) != std::string::npos || msg.find(".pgm") != std::string::npos) << msg;
    }
  }
}

// The navigable cells of a ROS map are exactly the documented rule: a free
// pixel whose centre is at least agent_radius + cell/2 from the centre of every
// occupied pixel (the map at the grid's 0.05 m). Walls once came out a cell
// thicker on their +x and +z faces (the horizontal rays marked the cell beyond
// the face they left by), which closed 0.25 m gaps that a 0.1 m agent passes.
TEST(OccupancyMap, NavigableCellsAreExactlyTheClearanceRule) {
  OccupancyMap m;
  m.width = 80;
  m.height = 60;
  m.resolution = 0.05f;
  m.origin_x = -1.0f;
  m.origin_y = 0.5f;
  m.cells.assign(std::size_t(m.width) * m.height, 0);
  auto at = [&](int x, int y) -> signed char& { return m.cells[std::size_t(y) * m.width + x]; };
  for (int x = 0; x < m.width; ++x) at(x, 0) = at(x, m.height - 1) = 100;
  for (int y = 0; y < m.height; ++y) at(0, y) = at(m.width - 1, y) = 100;
  // A wall across the middle (pixel column 40) with a 0.25 m gap (5 pixels) and a 0.15 m gap (3 pixels).
  for (int y = 0; y < m.height; ++y) at(40, y) = 100;
  for (int y = 10; y < 15; ++y) at(40, y) = 0;
  for (int y = 40; y < 43; ++y) at(40, y) = 0;
  // A horizontal wall stub and a pillar, so that every face direction is there.
  for (int x = 10; x < 30; ++x) at(x, 30) = at(x, 31) = 100;
  at(60, 20) = at(61, 20) = at(60, 21) = at(61, 21) = 100;
  const auto dir = std::filesystem::temp_directory_path() / "feudalnav_map_rule";
  std::filesystem::create_directories(dir);
  write_occupancy_map(m, (dir / "rule.yaml").string());
  const NavGridConfig cfg;  // 0.05 m cells, radius 0.1 m
  const RayScene rays(load_scene((dir / "rule.yaml").string()));
  const NavGrid grid = NavGrid::build(rays, cfg);

  const float need = cfg.agent_radius + 0.5f * cfg.cell_size;
  int expected = 0, wrong = 0;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      bool free_enough = at(x, y) == 0;
      for (int qy = std::max(0, y - 4); free_enough && qy <= std::min(m.height - 1, y + 4); ++qy)
        for (int qx = std::max(0, x - 4); free_enough && qx <= std::min(m.width - 1, x + 4); ++qx)
          if (at(qx, qy) != 0 && std::hypot(float(qx - x), float(qy - y)) * m.resolution < need - 1e-4f) free_enough = false;
      expected += free_enough;
      // Pixel centre in Habitat's frame: x = map x, z = -map y (row 0 is the top of the image).
      const float wx = m.origin_x + (x + 0.5f) * m.resolution, wy = m.origin_y + (m.height - 1 - y + 0.5f) * m.resolution;
      wrong += grid.is_navigable(wx, -wy) != free_enough;
    }
  EXPECT_EQ(wrong, 0) << "of " << expected << " cells the rule makes navigable";
  EXPECT_EQ(int(grid.navigable_cell_count()), expected);
  // The 0.25 m gap joins the two halves: one island.
  EXPECT_EQ(grid.island_count(), 1);
}
