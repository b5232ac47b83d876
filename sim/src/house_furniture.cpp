// Furniture and decorations of one room. Furniture is built from boxes in a
// wall-relative frame (u along the wall, d out from it, y up) so one
// description serves all four walls; materials come from a small shared
// catalogue, so the same sofa fabric or oak table turns up in many rooms and
// houses, while posters, pictures, rugs and book spines are unique textures.
#include <algorithm>
#include <cmath>

#include "feudalnav/sim/mesh_builder.hpp"
#include "house_builder.hpp"
#include "procedural_textures.hpp"

namespace fn::sim::detail {

namespace {

using V3 = Eigen::Vector3f;
using V2 = Eigen::Vector2f;

enum Slot { kWoodA, kWoodB, kLaminate, kFabric, kFabric2, kLinen, kMetal, kCeramic, kScreen, kLeaf, kPot, kCounterTop, kSlots };

/// The shared catalogue; `variant` picks among a few versions of each slot.
Material catalogue(Slot s, int variant) {
  Material m;
  const int v = variant % 3;
  m.name = "cat_" + std::to_string(static_cast<int>(s)) + "_" + std::to_string(v);
  switch (s) {
    case kWoodA:
    case kWoodB: {
      static const V3 woods[3] = {{0.62f, 0.42f, 0.24f}, {0.38f, 0.24f, 0.14f}, {0.78f, 0.64f, 0.45f}};
      m.pattern = Material::Pattern::Wood;
      m.albedo = woods[(v + (s == kWoodB)) % 3];
      m.secondary = m.albedo * 0.65f;
      m.pattern_scale = 8.0f;
      break;
    }
    case kLaminate: {
      static const V3 c[3] = {{0.92f, 0.92f, 0.9f}, {0.25f, 0.27f, 0.3f}, {0.55f, 0.68f, 0.62f}};
      m.albedo = c[v];
      m.secondary = c[v] * 0.9f;
      m.pattern = Material::Pattern::Noise;
      m.pattern_scale = 12.0f;
      break;
    }
    case kFabric:
    case kFabric2: {
      static const V3 c[4] = {{0.45f, 0.47f, 0.5f}, {0.2f, 0.3f, 0.55f}, {0.6f, 0.22f, 0.2f}, {0.35f, 0.5f, 0.3f}};
      m.albedo = c[(v + (s == kFabric2 ? 2 : 0)) % 4];
      m.secondary = m.albedo * 0.7f;
      m.pattern = s == kFabric2 ? Material::Pattern::Checker : Material::Pattern::Noise;
      m.pattern_scale = s == kFabric2 ? 6.0f : 15.0f;
      break;
    }
    case kLinen: {
      static const V3 c[3] = {{0.9f, 0.88f, 0.82f}, {0.7f, 0.8f, 0.9f}, {0.92f, 0.75f, 0.7f}};
      m.albedo = c[v];
      m.secondary = c[(v + 1) % 3];
      m.pattern = Material::Pattern::Stripes;
      m.pattern_scale = 5.0f;
      break;
    }
    case kMetal: m.albedo = {0.22f, 0.22f, 0.24f}; m.secondary = {0.3f, 0.3f, 0.32f}; m.pattern = Material::Pattern::Noise; m.pattern_scale = 20; break;
    case kCeramic: m.albedo = {0.94f, 0.94f, 0.96f}; break;
    case kScreen: m.albedo = {0.05f, 0.05f, 0.06f}; break;
    case kLeaf: m.albedo = {0.2f, 0.5f, 0.18f}; m.secondary = {0.1f, 0.3f, 0.1f}; m.pattern = Material::Pattern::Noise; m.pattern_scale = 10; break;
    case kPot: m.albedo = {0.7f, 0.38f, 0.25f}; m.secondary = {0.5f, 0.28f, 0.2f}; m.pattern = Material::Pattern::Stripes; m.pattern_scale = 12; break;
    case kCounterTop: {
      static const V3 c[3] = {{0.3f, 0.3f, 0.32f}, {0.85f, 0.83f, 0.78f}, {0.55f, 0.45f, 0.35f}};
      m.albedo = c[v];
      m.secondary = c[(v + 1) % 3];
      m.pattern = Material::Pattern::Noise;
      m.pattern_scale = 9.0f;
      break;
    }
    default: break;
  }
  return m;
}

struct Part {
  float u0, u1, d0, d1, y0, y1;
  int slot;  ///< Slot, or -1 - k for the k-th texture of the item (front quad at d1)
};

struct Item {
  float w = 1, dp = 1, h = 1;
  std::vector<Part> parts;
  std::vector<Texture> textures;  ///< for parts with slot < 0 (textured front faces)
};

void legs(Item& it, float inset, float top, int slot) {
  const float s = 0.05f;
  it.parts.push_back({inset, inset + s, inset, inset + s, 0, top, slot});
  it.parts.push_back({it.w - inset - s, it.w - inset, inset, inset + s, 0, top, slot});
  it.parts.push_back({inset, inset + s, it.dp - inset - s, it.dp - inset, 0, top, slot});
  it.parts.push_back({it.w - inset - s, it.w - inset, it.dp - inset - s, it.dp - inset, 0, top, slot});
}

Item table(float w, float dp, float h, int slot) {
  Item it{w, dp, h, {}, {}};
  it.parts.push_back({0, w, 0, dp, h - 0.04f, h, slot});
  legs(it, 0.04f, h - 0.04f, slot);
  return it;
}

Item bed(Rng& r) {
  const float w = r.chance(0.5) ? r.uniform(1.4f, 1.8f) : r.uniform(0.9f, 1.1f);
  Item it{w, 2.05f, 1.05f, {}, {}};
  it.parts.push_back({0, w, 0, 2.05f, 0, 0.35f, kWoodA});
  it.parts.push_back({0.03f, w - 0.03f, 0.05f, 2.0f, 0.35f, 0.55f, kLinen});
  it.parts.push_back({0, w, 0, 0.07f, 0, 1.05f, kWoodA});  // headboard
  it.parts.push_back({0.1f, w / 2 - 0.05f, 0.1f, 0.5f, 0.55f, 0.68f, kCeramic});  // pillows
  if (w > 1.2f) it.parts.push_back({w / 2 + 0.05f, w - 0.1f, 0.1f, 0.5f, 0.55f, 0.68f, kCeramic});
  it.parts.push_back({0.02f, w - 0.02f, 1.2f, 2.02f, 0.5f, 0.58f, kFabric2});  // blanket end
  return it;
}

Item sofa(Rng& r) {
  const float w = r.uniform(1.7f, 2.3f);
  Item it{w, 0.9f, 0.85f, {}, {}};
  it.parts.push_back({0, w, 0, 0.9f, 0.08f, 0.45f, kFabric});
  it.parts.push_back({0, w, 0, 0.22f, 0.45f, 0.85f, kFabric});
  it.parts.push_back({0, 0.18f, 0.22f, 0.9f, 0.45f, 0.62f, kFabric});
  it.parts.push_back({w - 0.18f, w, 0.22f, 0.9f, 0.45f, 0.62f, kFabric});
  it.parts.push_back({0.3f, 0.7f, 0.22f, 0.35f, 0.45f, 0.8f, kFabric2});  // cushion
  legs(it, 0.02f, 0.08f, kWoodB);
  return it;
}

Item armchair() {
  Item it{0.85f, 0.85f, 0.85f, {}, {}};
  it.parts.push_back({0, 0.85f, 0, 0.85f, 0.1f, 0.45f, kFabric2});
  it.parts.push_back({0, 0.85f, 0, 0.2f, 0.45f, 0.85f, kFabric2});
  it.parts.push_back({0, 0.15f, 0.2f, 0.85f, 0.45f, 0.62f, kFabric2});
  it.parts.push_back({0.7f, 0.85f, 0.2f, 0.85f, 0.45f, 0.62f, kFabric2});
  legs(it, 0.02f, 0.1f, kWoodB);
  return it;
}

Item shelf(Rng& r, std::uint64_t tex_seed) {
  const float w = r.uniform(0.8f, 1.4f), h = r.uniform(1.5f, 2.0f), dp = 0.35f;
  Item it{w, dp, h, {}, {}};
  it.parts.push_back({0, 0.03f, 0, dp, 0, h, kWoodB});
  it.parts.push_back({w - 0.03f, w, 0, dp, 0, h, kWoodB});
  it.parts.push_back({0, w, 0, 0.02f, 0, h, kWoodB});
  const int rows = static_cast<int>(h / 0.38f);
  for (int i = 0; i <= rows; ++i) {
    const float y = std::min(h - 0.03f, i * (h - 0.03f) / rows);
    it.parts.push_back({0.03f, w - 0.03f, 0, dp, y, y + 0.03f, kWoodB});
    if (i < rows) {
      it.textures.push_back(make_books(tex_seed * 31 + i));
      // Book block slightly set back from the shelf front.
      it.parts.push_back({0.04f, w - 0.04f, 0.02f, dp - 0.04f, y + 0.03f, y + 0.03f + 0.26f,
                          -1 - static_cast<int>(it.textures.size() - 1)});
    }
  }
  return it;
}

Item wardrobe(Rng& r) {
  const float w = r.uniform(1.0f, 1.8f);
  Item it{w, 0.6f, 2.0f, {}, {}};
  it.parts.push_back({0, w, 0, 0.58f, 0.05f, 2.0f, kLaminate});
  it.parts.push_back({0.02f, w - 0.02f, 0, 0.55f, 0, 0.05f, kWoodB});
  it.parts.push_back({w / 2 - 0.006f, w / 2 + 0.006f, 0.58f, 0.6f, 0.1f, 1.95f, kMetal});  // door gap line
  it.parts.push_back({w / 2 - 0.08f, w / 2 - 0.05f, 0.58f, 0.63f, 0.9f, 1.2f, kMetal});    // handles
  it.parts.push_back({w / 2 + 0.05f, w / 2 + 0.08f, 0.58f, 0.63f, 0.9f, 1.2f, kMetal});
  return it;
}

Item counter(Rng& r, float max_len) {
  const float w = std::min(max_len, r.uniform(1.8f, 3.2f));
  Item it{w, 0.62f, 2.2f, {}, {}};
  it.parts.push_back({0, w, 0, 0.58f, 0.1f, 0.88f, kLaminate});
  it.parts.push_back({0, w, 0, 0.62f, 0.88f, 0.92f, kCounterTop});
  const int doors = std::max(1, static_cast<int>(w / 0.6f));
  for (int i = 1; i < doors; ++i) {
    const float u = i * w / doors;
    it.parts.push_back({u - 0.005f, u + 0.005f, 0.58f, 0.59f, 0.12f, 0.86f, kMetal});
  }
  it.parts.push_back({0, w, 0, 0.35f, 1.45f, 2.1f, kLaminate});  // upper cabinets
  it.parts.push_back({w * 0.3f, w * 0.3f + 0.5f, 0.1f, 0.5f, 0.92f, 0.95f, kMetal});  // hob / sink
  return it;
}

Item box_item(float w, float dp, float h, int slot) {
  Item it{w, dp, h, {}, {}};
  it.parts.push_back({0, w, 0, dp, 0, h, slot});
  return it;
}

Item plant(Rng& r) {
  const float s = r.uniform(0.35f, 0.5f), h = r.uniform(0.8f, 1.5f);
  Item it{s, s, h, {}, {}};
  it.parts.push_back({0.05f, s - 0.05f, 0.05f, s - 0.05f, 0, 0.35f, kPot});
  it.parts.push_back({0, s, 0, s, 0.35f, h, kLeaf});
  return it;
}

Item tv_unit(Rng& r, std::uint64_t tex_seed) {
  const float w = r.uniform(1.2f, 1.8f);
  Item it{w, 0.45f, 1.25f, {}, {}};
  it.parts.push_back({0, w, 0, 0.45f, 0, 0.5f, kWoodA});
  it.parts.push_back({w * 0.15f, w * 0.85f, 0.12f, 0.18f, 0.55f, 0.55f + w * 0.7f * 0.56f, kScreen});
  it.textures.push_back(make_poster(tex_seed, 16.0f / 9.0f));
  it.parts.push_back({w * 0.15f + 0.02f, w * 0.85f - 0.02f, 0.12f, 0.181f, 0.57f, 0.53f + w * 0.7f * 0.56f, -1});
  it.parts.push_back({w * 0.45f, w * 0.55f, 0.1f, 0.2f, 0.5f, 0.55f, kMetal});
  return it;
}

Item toilet() {
  Item it{0.4f, 0.7f, 0.8f, {}, {}};
  it.parts.push_back({0.05f, 0.35f, 0.15f, 0.65f, 0, 0.42f, kCeramic});
  it.parts.push_back({0, 0.4f, 0, 0.2f, 0.42f, 0.8f, kCeramic});
  return it;
}

Item bathtub() {
  Item it{1.65f, 0.75f, 0.58f, {}, {}};
  it.parts.push_back({0, 1.65f, 0, 0.75f, 0, 0.58f, kCeramic});
  it.parts.push_back({0.2f, 0.3f, 0, 0.1f, 0.58f, 1.1f, kMetal});
  return it;
}

Item sink_unit() {
  Item it{0.8f, 0.5f, 0.9f, {}, {}};
  it.parts.push_back({0, 0.8f, 0, 0.5f, 0, 0.85f, kLaminate});
  it.parts.push_back({0.05f, 0.75f, 0, 0.5f, 0.85f, 0.9f, kCeramic});
  return it;
}

/// Dining table with chairs around it (free-standing).
Item dining_set(Rng& r) {
  const float tw = r.uniform(1.2f, 1.8f), td = r.uniform(0.8f, 0.95f), cs = 0.45f;
  Item it{tw + 2 * 0.35f, td + 2 * 0.4f, 0.95f, {}, {}};
  const float ox = 0.35f, oz = 0.4f;
  Item t = table(tw, td, 0.75f, kWoodA);
  for (auto p : t.parts) {
    p.u0 += ox; p.u1 += ox; p.d0 += oz; p.d1 += oz;
    it.parts.push_back(p);
  }
  const int per_side = tw > 1.5f ? 2 : 1;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < per_side; ++k) {
      const float cu = ox + (k + 0.5f) * tw / per_side - cs / 2;
      const float d0 = side == 0 ? 0.0f : it.dp - cs, d1 = d0 + cs;
      it.parts.push_back({cu, cu + cs, d0, d1, 0.42f, 0.46f, kWoodB});
      const float b0 = side == 0 ? d0 : d1 - 0.05f;
      it.parts.push_back({cu, cu + cs, b0, b0 + 0.05f, 0.46f, 0.95f, kWoodB});
      it.parts.push_back({cu, cu + 0.04f, d0, d0 + 0.04f, 0, 0.42f, kWoodB});
      it.parts.push_back({cu + cs - 0.04f, cu + cs, d1 - 0.04f, d1, 0, 0.42f, kWoodB});
      it.parts.push_back({cu, cu + 0.04f, d1 - 0.04f, d1, 0, 0.42f, kWoodB});
      it.parts.push_back({cu + cs - 0.04f, cu + cs, d0, d0 + 0.04f, 0, 0.42f, kWoodB});
    }
  return it;
}

Item desk_with_chair(Rng& r, std::uint64_t tex_seed) {
  const float w = r.uniform(1.0f, 1.5f);
  Item it = table(w, 0.65f, 0.75f, kWoodA);
  it.dp = 1.15f;
  // Monitor with its picture, and a chair pulled up.
  it.parts.push_back({w / 2 - 0.3f, w / 2 + 0.3f, 0.1f, 0.14f, 0.85f, 1.2f, kScreen});
  it.textures.push_back(make_poster(tex_seed, 0.6f / 0.35f));
  it.parts.push_back({w / 2 - 0.28f, w / 2 + 0.28f, 0.1f, 0.141f, 0.87f, 1.18f, -1});
  it.parts.push_back({w / 2 - 0.03f, w / 2 + 0.03f, 0.1f, 0.14f, 0.75f, 0.85f, kMetal});
  it.parts.push_back({w / 2 - 0.24f, w / 2 + 0.24f, 0.7f, 1.15f, 0.45f, 0.5f, kFabric});
  it.parts.push_back({w / 2 - 0.24f, w / 2 + 0.24f, 1.1f, 1.15f, 0.5f, 0.95f, kFabric});
  it.parts.push_back({w / 2 - 0.03f, w / 2 + 0.03f, 0.9f, 0.96f, 0.0f, 0.45f, kMetal});
  return it;
}

/// Inner rectangle of a room (inside its half-walls).
struct Inner {
  float x0, z0, x1, z1;
};

/// Wall frame: u to the viewer's right when facing wall `side`, d into the room.
V3 wall_point(const Inner& in, int side, float a, float w, float u, float d, float y) {
  switch (side) {
    case 0: return V3(a + u, y, in.z0 + d);
    case 1: return V3(a + w - u, y, in.z1 - d);
    case 2: return V3(in.x0 + d, y, a + w - u);
    default: return V3(in.x1 - d, y, a + u);
  }
}

Footprint footprint_of(const V3& p, const V3& q) {
  return {std::min(p.x(), q.x()), std::min(p.z(), q.z()), std::max(p.x(), q.x()), std::max(p.z(), q.z())};
}

struct RoomState {
  int room;
  Inner in;
  std::vector<Footprint> taken;                       // furniture + door clearances
  std::vector<std::vector<std::pair<Interval, float>>> wall_use{4};  // per side: span and top height
};

int textured_material(SceneBuilder& b, Texture tex) {
  Material m;
  m.name = "tex_" + tex.name;
  m.albedo = {1, 1, 1};
  m.texture = b.texture(std::move(tex));
  return b.material(m);
}

/// Emits an item's boxes and textured quads at wall side `side` (a = start along the wall)
/// or free-standing (side < 0, origin (a, c) = min corner, rotated when `turn`).
void emit(SceneBuilder& b, RoomState& st, Item& it, int side, float a, float c, bool turn, int variant) {
  std::vector<int> tex_mats;
  for (auto& t : it.textures) tex_mats.push_back(textured_material(b, std::move(t)));
  auto point = [&](float u, float d, float y) {
    if (side >= 0) return wall_point(st.in, side, a, it.w, u, d, y);
    return turn ? V3(a + d, y, c + u) : V3(a + u, y, c + d);
  };
  for (const Part& p : it.parts) {
    if (p.slot >= 0) {
      const int mat = b.material(catalogue(static_cast<Slot>(p.slot), variant + p.slot));
      b.box(st.room, mat, SurfaceKind::Furniture, point(p.u0, p.d0, p.y0), point(p.u1, p.d1, p.y1), p.y0 > 0.01f);
      if (p.y0 < 0.3f && p.y1 - p.y0 > 1.2f) {
        // Tall boxes (fridge, wardrobe) are hollow shells; an inner shelf makes them solid to
        // rays cast up from the floor, so a navigation grid cannot find free floor inside them.
        const V3 a = point(p.u0, p.d0, p.y0 + 0.5f), c = point(p.u1, p.d1, p.y0 + 0.5f);
        add_quad(b.mesh(st.room, mat, SurfaceKind::Furniture), V3(a.x(), a.y(), c.z()), V3(c.x(), a.y(), c.z()),
                 V3(c.x(), a.y(), a.z()), a);
      }
    } else {
      const int mat = tex_mats[-1 - p.slot];
      add_quad_uv(b.mesh(st.room, mat, SurfaceKind::Decoration), point(p.u0, p.d1, p.y0), point(p.u1, p.d1, p.y0),
                  point(p.u1, p.d1, p.y1), point(p.u0, p.d1, p.y1), V2(0, 1), V2(1, 1), V2(1, 0), V2(0, 0));
    }
  }
}

bool free_at(const RoomState& st, const Footprint& f, float gap) {
  if (f.x0 < st.in.x0 - 1e-4f || f.z0 < st.in.z0 - 1e-4f || f.x1 > st.in.x1 + 1e-4f || f.z1 > st.in.z1 + 1e-4f)
    return false;
  for (const auto& t : st.taken)
    if (f.overlaps(t, gap)) return false;
  return true;
}

bool place_against_wall(SceneBuilder& b, Rng& rng, RoomState& st, Item it, int variant,
                        const std::vector<std::vector<Interval>>& windows) {
  for (int attempt = 0; attempt < 40; ++attempt) {
    const int side = rng.integer(0, 3);
    const float lo = side < 2 ? st.in.x0 : st.in.z0, hi = side < 2 ? st.in.x1 : st.in.z1;
    if (hi - lo < it.w + 0.02f) continue;
    const float a = rng.uniform(lo, hi - it.w);
    const Footprint f = footprint_of(wall_point(st.in, side, a, it.w, 0, 0, 0), wall_point(st.in, side, a, it.w, it.w, it.dp, 0));
    if (!free_at(st, f, 0.05f)) continue;
    if (it.h > 0.95f) {  // tall furniture does not stand in front of a window
      bool blocked = false;
      for (const auto& wi : windows[side]) blocked |= wi.first < a + it.w && a < wi.second;
      if (blocked) continue;
    }
    st.taken.push_back(f);
    st.wall_use[side].push_back({{a, a + it.w}, it.h});
    emit(b, st, it, side, a, 0, false, variant);
    return true;
  }
  return false;
}

bool place_free(SceneBuilder& b, Rng& rng, RoomState& st, Item it, int variant, float clearance) {
  for (int attempt = 0; attempt < 40; ++attempt) {
    const bool turn = rng.chance(0.5);
    const float fx = turn ? it.dp : it.w, fz = turn ? it.w : it.dp;
    if (st.in.x1 - st.in.x0 < fx + 2 * clearance || st.in.z1 - st.in.z0 < fz + 2 * clearance) continue;
    const float x = rng.uniform(st.in.x0 + clearance, st.in.x1 - clearance - fx);
    const float z = rng.uniform(st.in.z0 + clearance, st.in.z1 - clearance - fz);
    const Footprint f{x, z, x + fx, z + fz};
    if (!free_at(st, f, clearance)) continue;
    st.taken.push_back(f);
    emit(b, st, it, -1, x, z, turn, variant);
    return true;
  }
  return false;
}

/// Picture/poster with a frame on a wall, above whatever stands there.
bool place_picture(SceneBuilder& b, Rng& rng, RoomState& st, const std::vector<std::vector<Interval>>& doors,
                   const std::vector<std::vector<Interval>>& windows, float wall_h, std::uint64_t tex_seed) {
  for (int attempt = 0; attempt < 30; ++attempt) {
    const int side = rng.integer(0, 3);
    const float w = rng.uniform(0.45f, 1.3f), h = w * rng.uniform(0.6f, 1.4f);
    const float lo = side < 2 ? st.in.x0 : st.in.z0, hi = side < 2 ? st.in.x1 : st.in.z1;
    if (hi - lo < w + 0.3f) continue;
    const float a = rng.uniform(lo + 0.1f, hi - w - 0.1f);
    float y0 = rng.uniform(1.05f, 1.5f);
    if (y0 + h > wall_h - 0.15f) y0 = wall_h - 0.15f - h;
    if (y0 < 0.7f) continue;
    bool ok = true;
    for (const auto& d : doors[side]) ok &= !(d.first - 0.15f < a + w && a < d.second + 0.15f);
    for (const auto& wi : windows[side]) ok &= !(wi.first - 0.1f < a + w && a < wi.second + 0.1f);
    for (const auto& [span, top] : st.wall_use[side])
      ok &= !(span.first - 0.05f < a + w && a < span.second + 0.05f && top > y0 - 0.1f);
    if (!ok) continue;
    st.wall_use[side].push_back({{a, a + w}, y0 + h});
    Item it{w, 0.03f, h, {}, {}};
    const float f = 0.035f;
    const int frame_slot = rng.chance(0.5) ? kWoodB : kMetal;
    it.parts.push_back({0, w, 0, 0.03f, y0 - f, y0, frame_slot});
    it.parts.push_back({0, w, 0, 0.03f, y0 + h, y0 + h + f, frame_slot});
    it.parts.push_back({0, f, 0, 0.03f, y0, y0 + h, frame_slot});
    it.parts.push_back({w - f, w, 0, 0.03f, y0, y0 + h, frame_slot});
    it.textures.push_back(make_poster(tex_seed, (w - 2 * f) / h));
    it.parts.push_back({f, w - f, 0, 0.02f, y0, y0 + h, -1});
    emit(b, st, it, side, a, 0, false, 0);
    return true;
  }
  return false;
}

}  // namespace

void furnish_room(SceneBuilder& b, Rng& rng, const Layout& L, int r, const HouseConfig& cfg,
                  std::uint64_t house_seed) {
  const RoomRect& R = L.rooms[r];
  const float ht = cfg.wall_thickness / 2;
  RoomState st{r, {R.x0 + ht, R.z0 + ht, R.x1 - ht, R.z1 - ht}, {}, std::vector<std::vector<std::pair<Interval, float>>>(4)};
  const std::uint64_t tex_base = house_seed * 1000 + static_cast<std::uint64_t>(r) * 50;
  int tex_n = 0;
  std::vector<std::vector<Interval>> doors(4), windows(4);
  // Keep a clear zone in front of every door so rooms stay connected.
  for (int side = 0; side < 4; ++side) {
    doors[side] = door_intervals(L, r, side);
    for (const auto& d : doors[side]) {
      const float a = d.first - 0.25f, w = d.second - d.first + 0.5f;
      st.taken.push_back(footprint_of(wall_point(st.in, side, a, w, 0, -ht, 0), wall_point(st.in, side, a, w, w, 1.1f, 0)));
    }
  }
  // Windows on outside walls.
  if (cfg.decorations && R.type != "corridor")
    for (int side = 0; side < 4; ++side)
      for (const auto& span : exterior_intervals(L, r, side)) {
        const float len = span.second - span.first;
        if (len < 1.6f || !rng.chance(0.7)) continue;
        const float w = std::min(len - 0.8f, rng.uniform(0.8f, 1.8f));
        const float a = rng.uniform(span.first + 0.4f, span.second - 0.4f - w);
        const float sill = rng.uniform(0.8f, 1.0f), top = std::min(L.wall_height - 0.25f, 2.15f);
        windows[side].push_back({a, a + w});
        Item it{w, 0.14f, top, {}, {}};
        it.textures.push_back(make_window(tex_base + 40 + tex_n++, w / (top - sill)));
        it.parts.push_back({0, w, 0, 0.005f, sill, top, -1});
        it.parts.push_back({-0.05f, w + 0.05f, 0, 0.14f, sill - 0.04f, sill, kCeramic});  // sill
        emit(b, st, it, side, a, 0, false, 0);
      }

  if (cfg.furniture) {
    const int v = rng.integer(0, 5);  // which catalogue variants this room uses
    auto wall = [&](Item it) { place_against_wall(b, rng, st, std::move(it), v, windows); };
    const std::uint64_t ts = tex_base + 10;
    if (R.type == "bedroom") {
      wall(bed(rng));
      wall(box_item(0.45f, 0.4f, 0.55f, kWoodA));
      if (rng.chance(0.7)) wall(wardrobe(rng));
      if (rng.chance(0.5)) wall(desk_with_chair(rng, ts + 1));
      if (rng.chance(0.5)) wall(shelf(rng, ts + 2));
      if (rng.chance(0.5)) wall(plant(rng));
    } else if (R.type == "living") {
      wall(sofa(rng));
      wall(tv_unit(rng, ts + 1));
      if (rng.chance(0.7)) wall(armchair());
      wall(shelf(rng, ts + 2));
      if (rng.chance(0.5)) wall(shelf(rng, ts + 3));
      wall(plant(rng));
      place_free(b, rng, st, table(rng.uniform(0.9f, 1.2f), rng.uniform(0.5f, 0.7f), 0.42f, kWoodA), v, 0.55f);
    } else if (R.type == "kitchen") {
      wall(counter(rng, std::max(R.x1 - R.x0, R.z1 - R.z0) - 0.6f));
      wall(box_item(0.7f, 0.68f, 1.85f, kLaminate));  // fridge
      if (R.area() > 11.0f) place_free(b, rng, st, dining_set(rng), v, 0.45f);
      if (rng.chance(0.5)) wall(plant(rng));
    } else if (R.type == "dining") {
      place_free(b, rng, st, dining_set(rng), v, 0.5f);
      wall(box_item(rng.uniform(1.2f, 1.8f), 0.45f, 0.85f, kWoodB));  // sideboard
      if (rng.chance(0.6)) wall(shelf(rng, ts + 2));
      wall(plant(rng));
    } else if (R.type == "office") {
      wall(desk_with_chair(rng, ts + 1));
      wall(shelf(rng, ts + 2));
      if (rng.chance(0.6)) wall(shelf(rng, ts + 3));
      if (rng.chance(0.5)) wall(armchair());
      if (rng.chance(0.5)) wall(plant(rng));
    } else if (R.type == "bathroom") {
      wall(bathtub());
      wall(toilet());
      wall(sink_unit());
    } else if (R.type == "corridor") {
      if (rng.chance(0.6)) wall(box_item(rng.uniform(0.8f, 1.2f), 0.32f, 0.8f, kWoodA));
      if (rng.chance(0.5)) wall(plant(rng));
    }
  }
  if (cfg.decorations) {
    // Pictures: about one per 3 m2 of floor, at least three: blank walls are what keypoint matchers lose.
    const int n = std::clamp(static_cast<int>(R.area() / 3.0f), 3, 8);
    for (int i = 0; i < n; ++i) place_picture(b, rng, st, doors, windows, L.wall_height, tex_base + 20 + i);
    // Rug in living rooms and bedrooms, under the furniture that may stand on it.
    if ((R.type == "living" || R.type == "bedroom" || R.type == "office") && rng.chance(0.8)) {
      const float w = std::min(st.in.x1 - st.in.x0 - 0.6f, rng.uniform(1.4f, 2.6f));
      const float d = std::min(st.in.z1 - st.in.z0 - 0.6f, rng.uniform(1.0f, 2.0f));
      if (w > 0.8f && d > 0.6f) {
        const float x = rng.uniform(st.in.x0 + 0.3f, st.in.x1 - 0.3f - w), z = rng.uniform(st.in.z0 + 0.3f, st.in.z1 - 0.3f - d);
        const int mat = textured_material(b, make_rug(tex_base + 30, w / d));
        add_quad_uv(b.mesh(r, mat, SurfaceKind::Decoration), V3(x, 0.006f, z + d), V3(x + w, 0.006f, z + d),
                    V3(x + w, 0.006f, z), V3(x, 0.006f, z), V2(0, 1), V2(1, 1), V2(1, 0), V2(0, 0));
      }
    }
    // Ceiling lamp.
    Material lamp;
    lamp.name = "lamp";
    lamp.albedo = {1.0f, 0.97f, 0.85f};
    const float cx = 0.5f * (R.x0 + R.x1), cz = 0.5f * (R.z0 + R.z1), s = 0.22f;
    b.box(r, b.material(lamp), SurfaceKind::Decoration, V3(cx - s, L.wall_height - 0.06f, cz - s),
          V3(cx + s, L.wall_height, cz + s), true);
  }
}

}  // namespace fn::sim::detail
