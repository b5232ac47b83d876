// ROS map_server occupancy maps (image + YAML) as 3-D scenes.
//
// YAML keys (map_server's): image (path relative to the YAML), resolution
// (m/pixel), origin [x, y, yaw] (pose of the image's lower-left pixel in the
// map frame), negate (0/1), occupied_thresh, free_thresh, mode (trinary only).
// As map_server: p = (255 - value) / 255 (or value / 255 when negate), a
// pixel is occupied when p > occupied_thresh, free when p < free_thresh,
// unknown otherwise.
//
// Frames: the ROS map is x forward, y left, z up; in Habitat's frame that is
// x_hab = x_map, z_hab = -y_map, y up. Occupied pixels become walls of
// `wall_height`; free pixels get floor (y = 0) and ceiling; unknown pixels get
// nothing (no floor: not navigable). The origin's yaw is applied too.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

struct OccupancyMap {
  int width = 0, height = 0;             ///< pixels
  std::vector<signed char> cells;        ///< row-major, top row first: 100 occupied, 0 free, -1 unknown
  float resolution = 0.05f;              ///< metres per pixel
  float origin_x = 0, origin_y = 0, origin_yaw = 0;
  std::string image_path;                ///< resolved path of the image
};

struct OccupancyMapOptions {
  float wall_height = 2.5f;
  float ceiling_height = 2.5f;  ///< <= 0: no ceiling
  /// Optional image (any format OpenCV reads) stretched over the map's floor, e.g. the map
  /// image itself or a floor plan; empty = procedural floor.
  std::string floor_image;
};

/// Reads and validates the YAML and its image. Throws std::runtime_error naming
/// the file and the problem (missing key, bad value, unreadable image).
OccupancyMap read_occupancy_map(const std::string& yaml_path);

/// Extrudes a map into a scene (one box per run of occupied pixels in a row).
Scene occupancy_map_scene(const OccupancyMap& map, const OccupancyMapOptions& options = {});

/// read_occupancy_map + occupancy_map_scene; options may also come from the
/// YAML's optional keys `wall_height` and `floor_image` (FeudalNav extensions).
Scene load_occupancy_map_scene(const std::string& yaml_path);

/// Writes a map as PGM + YAML (for tests and for exporting navigation grids).
void write_occupancy_map(const OccupancyMap& map, const std::string& yaml_path);

}  // namespace fn::sim
