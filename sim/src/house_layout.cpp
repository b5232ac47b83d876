// House layout: a rectangle split recursively (BSP) into rooms, optionally
// with a corridor strip across it and a corner room removed (L-shaped
// houses); doors on a random spanning tree of the room adjacency graph plus a
// few extra loops, so every room is reachable.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "house_builder.hpp"

namespace fn::sim::detail {

namespace {

constexpr float kMinSide = 2.3f;  // narrowest room
constexpr float kEps = 1e-4f;

/// Shared wall between two rooms, if they touch along at least `min_len`.
bool shared_wall(const RoomRect& a, const RoomRect& b, float min_len, Door& d) {
  auto overlap = [&](float a0, float a1, float b0, float b1, float& lo, float& hi) {
    lo = std::max(a0, b0);
    hi = std::min(a1, b1);
    return hi - lo >= min_len;
  };
  if (std::abs(a.x1 - b.x0) < kEps || std::abs(b.x1 - a.x0) < kEps) {
    d.along_z = true;
    d.line = std::abs(a.x1 - b.x0) < kEps ? a.x1 : a.x0;
    return overlap(a.z0, a.z1, b.z0, b.z1, d.lo, d.hi);
  }
  if (std::abs(a.z1 - b.z0) < kEps || std::abs(b.z1 - a.z0) < kEps) {
    d.along_z = false;
    d.line = std::abs(a.z1 - b.z0) < kEps ? a.z1 : a.z0;
    return overlap(a.x0, a.x1, b.x0, b.x1, d.lo, d.hi);
  }
  return false;
}

bool connected(const std::vector<RoomRect>& rooms) {
  if (rooms.empty()) return false;
  std::vector<int> seen(rooms.size(), 0), stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (std::size_t j = 0; j < rooms.size(); ++j) {
      Door d;
      if (!seen[j] && shared_wall(rooms[i], rooms[j], 1.4f, d)) {
        seen[j] = 1;
        stack.push_back(static_cast<int>(j));
      }
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](int s) { return s; });
}

}  // namespace

Layout make_layout(Rng& rng, const HouseConfig& cfg) {
  Layout L;
  L.wall_height = rng.uniform(2.5f, 2.95f);
  const float lo_area = std::max(cfg.min_area * 1.15f, 30.0f), hi_area = cfg.max_area * 0.95f;
  const float area = rng.uniform(lo_area, std::max(lo_area, hi_area));
  int target = static_cast<int>(std::lround(area / 18.0f)) + rng.integer(-1, 1);
  target = std::clamp(target, std::max(cfg.min_rooms, 3), std::min(cfg.max_rooms, 10));
  const float aspect = rng.uniform(1.0f, 1.7f);
  const float W = std::sqrt(area * aspect), D = area / W;

  std::vector<RoomRect> rooms;
  std::vector<char> is_corridor;
  // A corridor strip across the long axis for bigger houses.
  if (target >= 5 && rng.chance(0.6)) {
    const float cw = rng.uniform(1.25f, 1.6f);
    const float at = rng.uniform(0.38f, 0.62f) * D;
    const float c0 = std::clamp(at - cw / 2, kMinSide, D - kMinSide - cw);
    rooms.push_back({0, 0, W, c0, ""});
    rooms.push_back({0, c0, W, c0 + cw, "corridor"});
    rooms.push_back({0, c0 + cw, W, D, ""});
    is_corridor = {0, 1, 0};
  } else {
    rooms.push_back({0, 0, W, D, ""});
    is_corridor = {0};
  }
  // Split the largest splittable room along its long side until the count is reached.
  while (static_cast<int>(rooms.size()) < target) {
    int best = -1;
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      const auto& r = rooms[i];
      if (is_corridor[i] || std::max(r.x1 - r.x0, r.z1 - r.z0) < 2 * kMinSide) continue;
      if (best < 0 || r.area() > rooms[best].area()) best = static_cast<int>(i);
    }
    if (best < 0) break;
    RoomRect a = rooms[best], b = a;
    const bool split_x = (a.x1 - a.x0) >= (a.z1 - a.z0);
    const float len = split_x ? a.x1 - a.x0 : a.z1 - a.z0;
    const float t = std::clamp(rng.uniform(0.33f, 0.67f) * len, kMinSide, len - kMinSide);
    if (split_x) a.x1 = b.x0 = a.x0 + t;
    else a.z1 = b.z0 = a.z0 + t;
    rooms[best] = a;
    rooms.push_back(b);
    is_corridor.push_back(0);
  }
  // Sometimes remove a corner room: L-shaped or stepped outlines.
  if (rooms.size() >= 5 && rng.chance(0.45)) {
    for (int tries = 0; tries < 8; ++tries) {
      const int i = rng.integer(0, static_cast<int>(rooms.size()) - 1);
      const auto& r = rooms[i];
      const bool corner = (r.x0 < kEps || r.x1 > W - kEps) && (r.z0 < kEps || r.z1 > D - kEps);
      if (is_corridor[i] || !corner) continue;
      std::vector<RoomRect> rest = rooms;
      rest.erase(rest.begin() + i);
      float a = 0;
      for (const auto& q : rest) a += q.area();
      if (a < cfg.min_area * 1.05f || static_cast<int>(rest.size()) < std::max(cfg.min_rooms, 3) || !connected(rest))
        continue;
      rooms = rest;
      is_corridor.erase(is_corridor.begin() + i);
      break;
    }
  }
  // Room types: the biggest is the living room, the smallest a bathroom.
  std::vector<int> order(rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return rooms[a].area() > rooms[b].area(); });
  static const std::vector<std::string> kinds = {"living", "kitchen", "bedroom", "dining", "bedroom", "office",
                                                 "bedroom", "kitchen", "office"};
  std::size_t next = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    RoomRect& r = rooms[order[k]];
    if (!r.type.empty()) continue;  // corridor
    if (k == order.size() - 1 && order.size() >= 3 && r.area() < 14.0f) r.type = "bathroom";
    else r.type = kinds[std::min(next++, kinds.size() - 1)];
  }
  // Centre the house on the origin: scene centre is then inside (or near) it.
  const float ox = W / 2, oz = D / 2;
  for (auto& r : rooms) {
    r.x0 -= ox;
    r.x1 -= ox;
    r.z0 -= oz;
    r.z1 -= oz;
  }
  L.rooms = rooms;

  // Doors: random spanning tree (Prim-like from a random room), then extras.
  const int n = static_cast<int>(rooms.size());
  std::vector<char> in(n, 0);
  in[rng.integer(0, n - 1)] = 1;
  std::vector<std::pair<int, int>> used;
  auto add_door = [&](int a, int b, Door d) {
    const bool open_plan = rooms[a].type == "corridor" || rooms[b].type == "corridor" ||
                           (rooms[a].type == "living" && rooms[b].type != "bathroom" && rooms[b].type != "bedroom");
    // Open-plan pairs sometimes lose most of the wall between them: the two
    // rectangles then read as one L-, T- or U-shaped space.
    const bool merged = open_plan && rooms[a].type != "corridor" && rooms[b].type != "corridor" && rng.chance(0.35);
    float w = open_plan && rng.chance(0.5) ? rng.uniform(1.2f, 1.7f) : rng.uniform(0.85f, 1.0f);
    if (merged) w = d.hi - d.lo - 0.3f;
    w = std::min(w, d.hi - d.lo - 0.3f);
    const float start = merged ? d.lo + 0.15f : rng.uniform(d.lo + 0.25f, std::max(d.lo + 0.25f, d.hi - 0.25f - w));
    d.a = a;
    d.b = b;
    d.lo = start;
    d.hi = start + w;
    L.doors.push_back(d);
    used.emplace_back(std::min(a, b), std::max(a, b));
  };
  for (int added = 1; added < n; ++added) {
    std::vector<std::tuple<int, int, Door>> cand;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        Door d;
        if (in[a] && !in[b] && shared_wall(rooms[a], rooms[b], 1.4f, d)) {
          // Prefer routing through corridors, like real floor plans.
          const int weight = (rooms[a].type == "corridor" || rooms[b].type == "corridor") ? 3 : 1;
          for (int k = 0; k < weight; ++k) cand.emplace_back(a, b, d);
        }
      }
    if (cand.empty()) break;  // cannot happen for BSP layouts; stop rather than loop
    const auto& [a, b, d] = cand[rng.integer(0, static_cast<int>(cand.size()) - 1)];
    in[b] = 1;
    add_door(a, b, d);
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      Door d;
      if (std::find(used.begin(), used.end(), std::make_pair(a, b)) != used.end()) continue;
      if (shared_wall(rooms[a], rooms[b], 1.4f, d) && rng.chance(0.2)) add_door(a, b, d);
    }
  return L;
}

}  // namespace fn::sim::detail

namespace fn::sim::detail {

Interval side_extent(const RoomRect& r, int side) { return side < 2 ? Interval{r.x0, r.x1} : Interval{r.z0, r.z1}; }

namespace {
float side_line(const RoomRect& r, int side) {
  switch (side) {
    case 0: return r.z0;
    case 1: return r.z1;
    case 2: return r.x0;
    default: return r.x1;
  }
}
}  // namespace

std::vector<Interval> door_intervals(const Layout& L, int room, int side) {
  const RoomRect& r = L.rooms[room];
  const float line = side_line(r, side);
  std::vector<Interval> out;
  for (const Door& d : L.doors)
    if ((d.a == room || d.b == room) && d.along_z == (side >= 2) && std::abs(d.line - line) < 1e-4f)
      out.emplace_back(d.lo, d.hi);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Interval> subtract(Interval span, const std::vector<Interval>& holes) {
  std::vector<Interval> out;
  float at = span.first;
  for (const auto& h : holes) {
    if (h.second <= at || h.first >= span.second) continue;
    if (h.first > at) out.emplace_back(at, h.first);
    at = std::max(at, h.second);
  }
  if (at < span.second) out.emplace_back(at, span.second);
  return out;
}

std::vector<Interval> exterior_intervals(const Layout& L, int room, int side) {
  const RoomRect& r = L.rooms[room];
  const float line = side_line(r, side);
  std::vector<Interval> covered;
  for (std::size_t j = 0; j < L.rooms.size(); ++j) {
    if (static_cast<int>(j) == room) continue;
    const RoomRect& o = L.rooms[j];
    const int opposite = side ^ 1;  // 0<->1, 2<->3
    if (std::abs(side_line(o, opposite) - line) > 1e-4f) continue;
    const Interval e = side_extent(o, opposite);
    covered.push_back(e);
  }
  std::sort(covered.begin(), covered.end());
  return subtract(side_extent(r, side), covered);
}

}  // namespace fn::sim::detail
