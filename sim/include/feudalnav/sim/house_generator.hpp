// Seeded procedural houses: rooms of varied size joined by doors and
// corridors, furniture as real obstacles, per-room wall/floor/ceiling
// materials and decorations (posters, pictures, windows, rugs) distinctive
// enough for keypoint matching, with some furniture repeating across rooms and
// houses as in real homes. The same seed always gives the same house.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

struct HouseConfig {
  int min_rooms = 3, max_rooms = 10;
  float min_area = 40.0f, max_area = 200.0f;  ///< total floor area, m2
  float wall_thickness = 0.12f;               ///< between two rooms (each room owns half)
  float door_height = 2.05f;
  bool furniture = true;
  bool decorations = true;
  /// The plain appearance: every surface a flat colour, no texture or pattern;
  /// the same geometry as without (so the same grid and episodes).
  bool plain = false;
};

/// Generates the house for `seed`. Scene::rooms is filled (one Room per room,
/// in the same order as Mesh::room ids); floors sit at y = 0.
Scene generate_house(std::uint64_t seed, const HouseConfig& config = {});

/// The named splits: "train" (200 houses), "val" (20), "test" (14),
/// "test-plain" (the 14 test houses in the plain appearance, never trained
/// on) and "val-plain" (the val houses so, to check calibrations). The seed ranges of train, val and test are disjoint, so no house
/// appears in two of them.
const std::vector<std::string>& split_names();
/// Number of houses in a split; throws std::invalid_argument for an unknown name.
int split_size(const std::string& split);
/// True for the splits whose houses have the plain appearance (test-plain, val-plain).
bool split_is_plain(const std::string& split);
/// The seed of house `index` of a split; throws std::out_of_range past the end.
std::uint64_t split_seed(const std::string& split, int index);
/// Scene specs for load_scene(): "gen:<split>/<i>" for every house of the split.
std::vector<std::string> split_scene_specs(const std::string& split);

}  // namespace fn::sim
