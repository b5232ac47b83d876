// House assembly: layout -> per-room floor, ceiling, walls with door
// openings and frames, skirting -> furniture and decorations; plus the named
// splits and their disjoint seed ranges.
#include "feudalnav/sim/house_generator.hpp"

#include <cmath>
#include <stdexcept>

#include "feudalnav/sim/mesh_builder.hpp"
#include "house_builder.hpp"
#include "house_style.hpp"

namespace fn::sim {

namespace detail {

int SceneBuilder::material(const Material& m) {
  if (auto it = material_by_name_.find(m.name); it != material_by_name_.end()) return it->second;
  const int id = static_cast<int>(scene.materials.size());
  scene.materials.push_back(m);
  material_by_name_[m.name] = id;
  return id;
}

int SceneBuilder::texture(Texture t) {
  scene.textures.push_back(std::move(t));
  return static_cast<int>(scene.textures.size()) - 1;
}

Mesh& SceneBuilder::mesh(int room, int material, SurfaceKind kind) {
  const auto key = std::make_tuple(room, material, static_cast<int>(kind));
  auto it = mesh_by_key_.find(key);
  if (it == mesh_by_key_.end()) {
    Mesh m;
    m.material = material;
    m.kind = kind;
    m.room = room;
    m.name = (room >= 0 ? "room" + std::to_string(room) + "_" : std::string("house_")) +
             scene.materials[material].name;
    scene.meshes.push_back(std::move(m));
    it = mesh_by_key_.emplace(key, static_cast<int>(scene.meshes.size()) - 1).first;
  }
  return scene.meshes[it->second];
}

void SceneBuilder::box(int room, int material, SurfaceKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                       bool bottom) {
  add_box(mesh(room, material, kind), a.cwiseMin(b), a.cwiseMax(b), bottom);
}

}  // namespace detail

namespace {

using detail::Interval;
using detail::Rng;
using V3 = Eigen::Vector3f;

Eigen::Vector3f hsv(float h, float s, float v) {
  h = h - std::floor(h);
  const float c = v * s, x = c * (1 - std::abs(std::fmod(h * 6, 2.0f) - 1)), m = v - c;
  Eigen::Vector3f rgb;
  const int k = static_cast<int>(h * 6) % 6;
  switch (k) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  return rgb + Eigen::Vector3f::Constant(m);
}

Material floor_material(Rng& rng, const std::string& type, const std::string& name) {
  Material m;
  m.name = name;
  if (type == "bathroom" || type == "kitchen" || (type == "corridor" && rng.chance(0.4))) {
    m.pattern = rng.chance(0.3) ? Material::Pattern::Checker : Material::Pattern::Tiles;
    m.albedo = hsv(rng.uniform(0, 1), rng.uniform(0.05f, 0.4f), rng.uniform(0.55f, 0.9f));
    m.secondary = m.pattern == Material::Pattern::Checker ? hsv(rng.uniform(0, 1), 0.2f, rng.uniform(0.15f, 0.4f))
                                                          : Eigen::Vector3f(0.35f, 0.33f, 0.3f);
    m.pattern_scale = rng.uniform(2.0f, 3.5f);
  } else {
    m.pattern = Material::Pattern::Wood;
    m.albedo = hsv(rng.uniform(0.05f, 0.11f), rng.uniform(0.4f, 0.7f), rng.uniform(0.45f, 0.8f));
    m.secondary = m.albedo * rng.uniform(0.55f, 0.75f);
    m.pattern_scale = rng.uniform(4.5f, 7.0f);  // planks 14-22 cm wide
  }
  return m;
}

Material wall_material(Rng& rng, const std::string& type, const std::string& name) {
  Material m;
  m.name = name;
  const float hue = rng.uniform(0, 1);
  m.albedo = hsv(hue, rng.uniform(0.1f, 0.45f), rng.uniform(0.65f, 0.92f));
  const int style = type == "bathroom" ? 2 : rng.integer(0, 3);
  switch (style) {
    case 0:  // striped wallpaper
      m.pattern = Material::Pattern::Stripes;
      m.secondary = hsv(hue + rng.uniform(-0.1f, 0.1f), rng.uniform(0.2f, 0.6f), rng.uniform(0.45f, 0.8f));
      m.pattern_scale = rng.uniform(2.5f, 7.0f);
      break;
    case 1:  // plaster
    case 3:
      m.pattern = Material::Pattern::Noise;
      m.secondary = m.albedo * rng.uniform(0.84f, 0.92f);
      m.pattern_scale = rng.uniform(6.0f, 12.0f);
      break;
    default:  // tiles
      m.pattern = Material::Pattern::Tiles;
      m.secondary = Eigen::Vector3f(0.85f, 0.85f, 0.82f) * rng.uniform(0.6f, 1.0f);
      m.pattern_scale = rng.uniform(3.0f, 6.0f);
      break;
  }
  return m;
}

void build_room_shell(detail::SceneBuilder& b, Rng& rng, const detail::Layout& L, int r, const HouseConfig& cfg,
                      std::uint64_t seed) {
  const detail::RoomRect& R = L.rooms[r];
  const float H = L.wall_height, ht = cfg.wall_thickness / 2;
  const std::string tag = "h" + std::to_string(seed) + "_r" + std::to_string(r);
  const int floor_m = b.material(floor_material(rng, R.type, tag + "_floor"));
  const int wall_m = b.material(wall_material(rng, R.type, tag + "_wall"));
  Material ceil;
  ceil.name = "ceiling";  // shared by every room and house
  ceil.pattern = Material::Pattern::Noise;
  ceil.albedo = {0.92f, 0.91f, 0.88f};
  ceil.secondary = {0.84f, 0.84f, 0.82f};
  ceil.pattern_scale = 8.0f;
  const int ceil_m = b.material(ceil);
  Material skirting;
  skirting.name = rng.chance(0.5) ? "skirting_white" : "skirting_dark";
  skirting.albedo = skirting.name == "skirting_white" ? V3(0.93f, 0.93f, 0.9f) : V3(0.3f, 0.2f, 0.12f);
  const int skirt_m = b.material(skirting);
  Material frame = skirting;
  frame.name = "door_frame";
  frame.albedo = {0.88f, 0.86f, 0.8f};
  const int frame_m = b.material(frame);

  add_quad(b.mesh(r, floor_m, SurfaceKind::Floor), V3(R.x0, 0, R.z1), V3(R.x1, 0, R.z1), V3(R.x1, 0, R.z0),
           V3(R.x0, 0, R.z0));
  {
    Mesh& m = b.mesh(r, ceil_m, SurfaceKind::Ceiling);
    add_quad(m, V3(R.x0, H, R.z0), V3(R.x1, H, R.z0), V3(R.x1, H, R.z1), V3(R.x0, H, R.z1));
  }
  // The room's half of each wall: a box inside its rectangle, cut at doors.
  for (int side = 0; side < 4; ++side) {
    const auto doors = detail::door_intervals(L, r, side);
    const Interval span = detail::side_extent(R, side);
    auto wall_box = [&](float a, float c, float y0, float y1, float inset, float depth, int mat, SurfaceKind k) {
      // a..c along the wall; the box runs from `inset` to `inset + depth` into the room.
      V3 p, q;
      switch (side) {
        case 0: p = V3(a, y0, R.z0 + inset); q = V3(c, y1, R.z0 + inset + depth); break;
        case 1: p = V3(a, y0, R.z1 - inset - depth); q = V3(c, y1, R.z1 - inset); break;
        case 2: p = V3(R.x0 + inset, y0, a); q = V3(R.x0 + inset + depth, y1, c); break;
        default: p = V3(R.x1 - inset - depth, y0, a); q = V3(R.x1 - inset, y1, c); break;
      }
      b.box(r, mat, k, p, q);
    };
    for (const auto& piece : detail::subtract(span, doors)) {
      wall_box(piece.first, piece.second, 0, H, 0, ht, wall_m, SurfaceKind::Wall);
      wall_box(piece.first + (piece.first > span.first + 1e-4f ? 0 : ht), piece.second - (piece.second < span.second - 1e-4f ? 0 : ht),
               0, 0.09f, ht, 0.015f, skirt_m, SurfaceKind::Decoration);
    }
    for (const auto& d : doors) {
      wall_box(d.first, d.second, cfg.door_height, H, 0, ht, wall_m, SurfaceKind::Wall);  // lintel
      // Frame: jambs just outside the opening and a head piece, standing proud of the wall.
      wall_box(d.first - 0.06f, d.first, 0, cfg.door_height + 0.06f, 0, ht + 0.02f, frame_m, SurfaceKind::Decoration);
      wall_box(d.second, d.second + 0.06f, 0, cfg.door_height + 0.06f, 0, ht + 0.02f, frame_m, SurfaceKind::Decoration);
      wall_box(d.first, d.second, cfg.door_height, cfg.door_height + 0.06f, 0, ht + 0.02f, frame_m,
               SurfaceKind::Decoration);
    }
  }
}

struct SplitDef {
  const char* name;
  int size;
  std::uint64_t base;
  bool plain;  ///< the plain appearance (house_style.hpp)
};
// test-plain: the test houses (same seeds, same geometry, same episodes) in the plain appearance;
// val-plain the val houses so, to check a calibration made on train houses before the test.
const SplitDef kSplits[] = {{"train", 200, 1000000, false},
                            {"val", 20, 2000000, false},
                            {"test", 14, 3000000, false},
                            {"test-plain", 14, 3000000, true},
                            {"val-plain", 20, 2000000, true}};

const SplitDef& split_def(const std::string& name) {
  for (const auto& s : kSplits)
    if (name == s.name) return s;
  throw std::invalid_argument("unknown split '" + name + "' (expected train, val, test, test-plain or val-plain)");
}

}  // namespace

Scene generate_house(std::uint64_t seed, const HouseConfig& cfg) {
  if (cfg.min_rooms > cfg.max_rooms || cfg.min_area > cfg.max_area)
    throw std::invalid_argument("HouseConfig: min greater than max");
  Rng rng(seed);
  detail::Layout L = detail::make_layout(rng, cfg);
  detail::SceneBuilder b;
  b.scene.name = "house_" + std::to_string(seed);
  for (std::size_t r = 0; r < L.rooms.size(); ++r) {
    const auto& R = L.rooms[r];
    b.scene.rooms.push_back(Room{R.type, {R.x0, R.z0}, {R.x1, R.z1}});
    build_room_shell(b, rng, L, static_cast<int>(r), cfg, seed);
  }
  for (std::size_t r = 0; r < L.rooms.size(); ++r)
    if (cfg.furniture || cfg.decorations) detail::furnish_room(b, rng, L, static_cast<int>(r), cfg, seed);
  if (cfg.plain) detail::make_plain(b.scene, seed);
  return std::move(b.scene);
}

const std::vector<std::string>& split_names() {
  static const std::vector<std::string> names = {"train", "val", "test", "test-plain", "val-plain"};
  return names;
}

int split_size(const std::string& split) { return split_def(split).size; }

bool split_is_plain(const std::string& split) { return split_def(split).plain; }

std::uint64_t split_seed(const std::string& split, int index) {
  const SplitDef& s = split_def(split);
  if (index < 0 || index >= s.size)
    throw std::out_of_range("house index " + std::to_string(index) + " out of range for split '" + split + "' (0.." +
                            std::to_string(s.size - 1) + ")");
  return s.base + static_cast<std::uint64_t>(index);
}

std::vector<std::string> split_scene_specs(const std::string& split) {
  std::vector<std::string> out;
  for (int i = 0; i < split_size(split); ++i) out.push_back("gen:" + split + "/" + std::to_string(i));
  return out;
}

}  // namespace fn::sim
