// NavGrid construction from rays, islands, snapping and sampling.
#include "feudalnav/sim/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "feudalnav/sim/raycast.hpp"
#include "nav_columns.hpp"
#include "recast_columns.hpp"

namespace fn::sim {

namespace {

/// The commonest floor height of a grid's cells (5 cm bins), as the lowest height
/// in that bin; nullopt when every cell is void.
std::optional<float> main_floor_height(const std::vector<CellState>& states, const std::vector<float>& floor_y) {
  std::map<long, std::size_t> cells_per_bin;
  for (std::size_t k = 0; k < states.size(); ++k)
    if (states[k] != CellState::Void) ++cells_per_bin[std::lround(std::floor(floor_y[k] / 0.05f))];
  if (cells_per_bin.empty()) return std::nullopt;
  const long mode = std::max_element(cells_per_bin.begin(), cells_per_bin.end(), [](const auto& p, const auto& q) {
                      return p.second < q.second;
                    })->first;
  float lowest = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < states.size(); ++k)
    if (states[k] != CellState::Void && std::lround(std::floor(floor_y[k] / 0.05f)) == mode)
      lowest = std::min(lowest, floor_y[k]);
  return lowest;
}

/// Recast's steps 1 and 2: the walking surface of each column from the heightfield's span tops,
/// chosen by the same rule as the rays' (the lowest walkable one, or the nearest floor_level
/// within floor_band); a column with spans but none to stand on is blocked (a wall, a cabinet).
void mark_surfaces_by_recast(const RayScene& rays, const NavGridConfig& cfg, Eigen::Vector2f origin, int width,
                             int height, std::vector<CellState>& states, std::vector<float>& floor_y) {
  const detail::RecastColumns columns(rays, cfg, origin, width, height);
  std::vector<detail::SpanSurface> spans;
  auto nearer = [&](float a, float b) {
    return cfg.floor_level ? std::abs(a - *cfg.floor_level) < std::abs(b - *cfg.floor_level) : a < b;
  };
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      columns.surfaces(i, j, spans);
      if (spans.empty()) continue;
      int best = -1, any = 0;
      for (int k = 0; k < static_cast<int>(spans.size()); ++k) {
        const float y = spans[static_cast<std::size_t>(k)].y;
        if (nearer(y, spans[static_cast<std::size_t>(any)].y)) any = k;
        const bool in_band = !cfg.floor_level || std::abs(y - *cfg.floor_level) <= cfg.floor_band;
        if (spans[static_cast<std::size_t>(k)].walkable && in_band &&
            (best < 0 || nearer(y, spans[static_cast<std::size_t>(best)].y)))
          best = k;
      }
      const std::size_t idx = static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
      floor_y[idx] = spans[static_cast<std::size_t>(best >= 0 ? best : any)].y;
      states[idx] = best >= 0 ? CellState::NearObstacle : CellState::Blocked;
    }
}

}  // namespace

const char* walkable_surface_name(WalkableSurface surface) {
  return surface == WalkableSurface::Recast ? "recast" : "rays";
}

WalkableSurface parse_walkable_surface(const std::string& name) {
  if (name == "rays") return WalkableSurface::Rays;
  if (name == "recast") return WalkableSurface::Recast;
  throw std::invalid_argument("walkable surface '" + name + "': expected rays or recast");
}

Eigen::Vector2i NavGrid::cell_of(float x, float z) const {
  return {static_cast<int>(std::floor((x - origin_.x()) / cell_)), static_cast<int>(std::floor((z - origin_.y()) / cell_))};
}

Eigen::Vector3f NavGrid::cell_center(int i, int j) const {
  return {origin_.x() + (static_cast<float>(i) + 0.5f) * cell_, floor_y(i, j),
          origin_.y() + (static_cast<float>(j) + 0.5f) * cell_};
}

bool NavGrid::is_navigable(float x, float z) const {
  if (!std::isfinite(x) || !std::isfinite(z)) return false;
  const Eigen::Vector2i c = cell_of(x, z);
  return navigable_cell(c.x(), c.y());
}

float NavGrid::floor_height(float x, float z) const {
  const Eigen::Vector2i c = cell_of(x, z);
  return floor_y(c.x(), c.y());
}

int NavGrid::island_of(float x, float z) const {
  if (!std::isfinite(x) || !std::isfinite(z)) return -1;
  const Eigen::Vector2i c = cell_of(x, z);
  return island_of_cell(c.x(), c.y());
}

float NavGrid::island_radius(int island) const {
  return island >= 0 && island < island_count() ? island_radius_[static_cast<std::size_t>(island)] : 0.0f;
}

std::size_t NavGrid::island_cell_count(int island) const {
  return island >= 0 && island < island_count() ? island_cells_[static_cast<std::size_t>(island)] : 0;
}

std::size_t NavGrid::navigable_cell_count() const {
  std::size_t n = 0;
  for (std::size_t c : island_cells_) n += c;
  return n;
}

std::optional<Eigen::Vector3f> NavGrid::snap(const Eigen::Vector3f& p, float max_distance) const {
  if (!p.allFinite()) return std::nullopt;
  if (is_navigable(p.x(), p.z())) return Eigen::Vector3f(p.x(), floor_height(p.x(), p.z()), p.z());
  const Eigen::Vector2i c = cell_of(p.x(), p.z());
  const int r = static_cast<int>(std::ceil(max_distance / cell_)) + 1;
  float best = std::numeric_limits<float>::infinity();
  std::optional<Eigen::Vector3f> out;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      const int i = c.x() + di, j = c.y() + dj;
      if (!navigable_cell(i, j)) continue;
      const Eigen::Vector3f q = cell_center(i, j);
      const float d = std::hypot(q.x() - p.x(), q.z() - p.z());
      if (d <= max_distance && d < best) {
        best = d;
        out = q;
      }
    }
  return out;
}

std::optional<Eigen::Vector3f> NavGrid::sample_navigable(std::mt19937_64& rng, float min_island_radius) const {
  // Rejection sampling over the grid first (cheap when most area qualifies), then an exact fallback.
  std::uniform_int_distribution<int> pick_i(0, std::max(0, width_ - 1)), pick_j(0, std::max(0, height_ - 1));
  std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
  auto point_in = [&](int i, int j) {
    const float x = origin_.x() + (static_cast<float>(i) + jitter(rng)) * cell_;
    const float z = origin_.y() + (static_cast<float>(j) + jitter(rng)) * cell_;
    return Eigen::Vector3f(x, floor_y(i, j), z);
  };
  if (width_ <= 0 || height_ <= 0) return std::nullopt;
  for (int attempt = 0; attempt < 4000; ++attempt) {
    const int i = pick_i(rng), j = pick_j(rng);
    const int isl = island_of_cell(i, j);
    if (isl >= 0 && island_radius(isl) >= min_island_radius) return point_in(i, j);
  }
  std::vector<int> candidates;
  for (int k = 0; k < width_ * height_; ++k)
    if (island_[static_cast<std::size_t>(k)] >= 0 && island_radius(island_[static_cast<std::size_t>(k)]) >= min_island_radius)
      candidates.push_back(k);
  if (candidates.empty()) return std::nullopt;
  const int k = candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
  return point_in(k % width_, k / width_);
}

void NavGrid::compute_islands() {
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  island_.assign(n, -1);
  island_radius_.clear();
  island_cells_.clear();
  std::vector<int> stack, members;
  for (int start = 0; start < static_cast<int>(n); ++start) {
    if (states_[static_cast<std::size_t>(start)] != CellState::Navigable || island_[static_cast<std::size_t>(start)] >= 0)
      continue;
    const int id = static_cast<int>(island_radius_.size());
    members.clear();
    stack.assign(1, start);
    island_[static_cast<std::size_t>(start)] = id;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      members.push_back(k);
      const int i = k % width_, j = k / width_;
      const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
      for (int q = 0; q < 4; ++q) {
        if (!navigable_cell(ni[q], nj[q])) continue;
        const int m = index(ni[q], nj[q]);
        if (island_[static_cast<std::size_t>(m)] >= 0) continue;
        island_[static_cast<std::size_t>(m)] = id;
        stack.push_back(m);
      }
    }
    // habitat-sim's PathFinder: radius = the largest 3-D distance from the island's centroid to any
    // vertex of its navmesh polygons, i.e. to the island's outermost point. Our island is the union
    // of its cells, so the farthest point is a cell corner (not a cell centre). Habitat's centroid is
    // the mean of its polygon vertices, which depends on Recast's polygonisation; we use the area
    // centroid (the mean of the cell centres), which equals it for convex polygon islands.
    Eigen::Vector3d centre(0, 0, 0);
    for (int k : members) centre += cell_center(k % width_, k / width_).cast<double>();
    centre /= static_cast<double>(members.size());
    const double h = 0.5 * static_cast<double>(cell_);
    double r2 = 0.0;
    for (int k : members) {
      const Eigen::Vector3d c = cell_center(k % width_, k / width_).cast<double>() - centre;
      const double dx = std::abs(c.x()) + h, dz = std::abs(c.z()) + h;
      r2 = std::max(r2, dx * dx + c.y() * c.y() + dz * dz);
    }
    const double r = std::sqrt(r2);
    island_radius_.push_back(static_cast<float>(r));
    island_cells_.push_back(members.size());
  }
}

NavGrid NavGrid::from_cells(int width, int height, float cell_size, Eigen::Vector2f origin_xz,
                            std::vector<CellState> states, std::vector<float> floor_y, const NavGridConfig& config) {
  if (width <= 0 || height <= 0 || !(cell_size > 0.0f))
    throw std::runtime_error("NavGrid::from_cells: bad dimensions or cell size");
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (states.size() != n) throw std::runtime_error("NavGrid::from_cells: states has the wrong size");
  if (floor_y.empty()) floor_y.assign(n, 0.0f);
  if (floor_y.size() != n) throw std::runtime_error("NavGrid::from_cells: floor_y has the wrong size");
  NavGrid g;
  g.config_ = config;
  g.config_.cell_size = cell_size;
  g.width_ = width;
  g.height_ = height;
  g.cell_ = cell_size;
  g.origin_ = origin_xz;
  g.states_ = std::move(states);
  g.floor_y_ = std::move(floor_y);
  g.compute_islands();
  return g;
}

NavGrid NavGrid::build(const RayScene& rays, const NavGridConfig& cfg) {
  if (!(cfg.cell_size > 0.0f) || !(cfg.agent_radius >= 0.0f) || !(cfg.agent_height > cfg.max_climb) ||
      !(cfg.max_climb >= 0.0f))
    throw std::runtime_error("NavGrid::build: bad configuration (cell_size > 0, radius >= 0, height > max_climb >= 0)");
  const Scene& scene = rays.scene();
  Eigen::Vector3f lo, hi;
  scene.bounds(lo, hi);
  if (!(lo.x() <= hi.x())) throw std::runtime_error("NavGrid::build: scene '" + scene.name + "' is empty");
  const float cs = cfg.cell_size;
  const float margin = 2.0f * cs;
  NavGrid g;
  g.config_ = cfg;
  g.cell_ = cs;
  g.origin_ = Eigen::Vector2f(lo.x() - margin, lo.z() - margin);
  g.width_ = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin) / cs));
  g.height_ = static_cast<int>(std::ceil((hi.z() - lo.z() + 2 * margin) / cs));
  if (static_cast<double>(g.width_) * g.height_ > 64e6)
    throw std::runtime_error("scene '" + scene.name + "' spans " + std::to_string(hi.x() - lo.x()) + " x " +
                             std::to_string(hi.z() - lo.z()) + " m: its navigation grid at " + std::to_string(cs) +
                             " m cells would need " + std::to_string(std::llround(double(g.width_) * g.height_ / 1e6)) +
                             "M cells, more than 64M (a corrupt or mis-scaled scene, or use a larger cell size)");
  const std::size_t n = static_cast<std::size_t>(g.width_) * static_cast<std::size_t>(g.height_);
  g.states_.assign(n, CellState::Void);
  g.floor_y_.assign(n, 0.0f);

  if (cfg.surface == WalkableSurface::Recast)
    mark_surfaces_by_recast(rays, cfg, g.origin_, g.width_, g.height_, g.states_, g.floor_y_);
  else
    g.mark_surfaces_by_rays(rays);

  // 3. Ledges, as Recast's filterLedgeSpans: a cell with a drop of more than max_climb to a
  //    neighbour is blocked (the top of a step, a table top's rim). The cell at the foot of
  //    the drop stays: the blocked rim above it keeps it at the clearance distance, as a wall
  //    would. Blocking both made every raised surface a cell wider.
  std::vector<char> ledge(n, 0);
  for (int j = 0; j < g.height_; ++j)
    for (int i = 0; i < g.width_; ++i) {
      const std::size_t a = static_cast<std::size_t>(g.index(i, j));
      if (g.states_[a] == CellState::Void) continue;
      const int ni[2] = {i + 1, i}, nj[2] = {j, j + 1};
      for (int q = 0; q < 2; ++q) {
        if (!g.in_bounds(ni[q], nj[q])) continue;
        const std::size_t b = static_cast<std::size_t>(g.index(ni[q], nj[q]));
        if (g.states_[b] == CellState::Void) continue;
        const float rise = g.floor_y_[b] - g.floor_y_[a];
        if (rise > cfg.max_climb) ledge[b] = 1;
        if (-rise > cfg.max_climb) ledge[a] = 1;
      }
    }
  for (std::size_t k = 0; k < n; ++k)
    if (ledge[k]) g.states_[k] = CellState::Blocked;

  // 4. Clearance: exact Euclidean distance from each free cell to the nearest blocked or void cell.
  cv::Mat free_mask(g.height_, g.width_, CV_8UC1);
  for (int j = 0; j < g.height_; ++j)
    for (int i = 0; i < g.width_; ++i)
      free_mask.at<unsigned char>(j, i) = g.states_[static_cast<std::size_t>(g.index(i, j))] == CellState::NearObstacle ? 1 : 0;
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const float need = (cfg.agent_radius + 0.5f * cs) / cs - 1e-3f;
  for (int j = 0; j < g.height_; ++j)
    for (int i = 0; i < g.width_; ++i) {
      const std::size_t idx = static_cast<std::size_t>(g.index(i, j));
      if (g.states_[idx] == CellState::NearObstacle && dist.at<float>(j, i) >= need) g.states_[idx] = CellState::Navigable;
    }
  g.compute_islands();
  if (cfg.surface == WalkableSurface::Recast && cfg.recast_min_region > 1) {
    // Habitat's navmesh drops regions under region_min_size^2 cells (rcBuildRegions): bits of
    // floor behind furniture, or on top of it, that no episode should start on.
    bool dropped = false;
    for (std::size_t k = 0; k < n; ++k) {
      const int isl = g.island_[k];
      if (isl >= 0 && g.island_cells_[static_cast<std::size_t>(isl)] < static_cast<std::size_t>(cfg.recast_min_region)) {
        g.states_[k] = CellState::NearObstacle;
        dropped = true;
      }
    }
    if (dropped) g.compute_islands();
  }
  return g;
}

// Steps 1 and 2 with Embree rays.
void NavGrid::mark_surfaces_by_rays(const RayScene& rays) {
  const NavGridConfig& cfg = config_;
  NavGrid& g = *this;
  const float cs = cell_;
  const std::size_t n = states_.size();
  const detail::ColumnProbe probe(rays, cfg);

  // 1. Vertical rays: floor height and head room per cell.
  std::vector<detail::ColumnHit> hits;
  std::vector<int> order;
  for (int j = 0; j < g.height_; ++j)
    for (int i = 0; i < g.width_; ++i) {
      const Eigen::Vector3f c = g.cell_center(i, j);
      probe.hits(c.x(), c.z(), hits);
      // Choose the walking surface: among walkable hits (lowest first, or nearest to
      // floor_level first and within floor_band of it), the first with head room; a
      // floor covered by a solid block (e.g. the ground under a raised platform) is skipped.
      order.clear();
      for (int k = 0; k < static_cast<int>(hits.size()); ++k) {
        const detail::ColumnHit& h = hits[static_cast<std::size_t>(k)];
        if (h.walkable && (!cfg.floor_level || std::abs(h.y - *cfg.floor_level) <= cfg.floor_band)) order.push_back(k);
      }
      if (order.empty()) continue;
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        const float ya = hits[static_cast<std::size_t>(a)].y, yb = hits[static_cast<std::size_t>(b)].y;
        return cfg.floor_level ? std::abs(ya - *cfg.floor_level) < std::abs(yb - *cfg.floor_level) : ya < yb;
      });
      int best = order.front();
      for (int k : order)
        if (!probe.head_blocked(hits, hits[static_cast<std::size_t>(k)].y)) {
          best = k;
          break;
        }
      const float fy = hits[static_cast<std::size_t>(best)].y;
      const bool blocked = probe.head_blocked(hits, fy);
      const std::size_t idx = static_cast<std::size_t>(g.index(i, j));
      g.floor_y_[idx] = probe.stand_on(hits, fy);
      g.states_[idx] = blocked ? CellState::Blocked : CellState::NearObstacle;
    }

  // 2. Horizontal rays along every row and column of cell centres, at several
  //    body heights: they catch thin vertical geometry the vertical rays miss.
  //    The heights are a fixed ladder from knee height over the lowest floor within
  //    agent_height of the main (commonest) floor up to body height over the highest: the floor's own
  //    rays do not move when a scan's table and bed tops are walkable surfaces too
  //    (the same house gives the same floor with or without surface kinds), and
  //    wall tops or another storey do not stretch the ladder.
  const std::optional<float> main_floor = main_floor_height(g.states_, g.floor_y_);
  float fmin = std::numeric_limits<float>::infinity(), fmax = -fmin;
  for (std::size_t k = 0; k < n; ++k)
    if (main_floor && g.states_[k] != CellState::Void && std::abs(g.floor_y_[k] - *main_floor) < cfg.agent_height) {
      fmin = std::min(fmin, g.floor_y_[k]);
      fmax = std::max(fmax, g.floor_y_[k]);
    }
  if (std::isfinite(fmin)) {
    std::vector<float> levels;
    const float y0 = fmin + cfg.max_climb + 0.03f;
    const float span = (fmin + cfg.agent_height - 0.03f) - y0;  // one floor's body heights
    const int steps = std::max(1, static_cast<int>(std::ceil(span / 0.25f)));
    const float y1 = fmax + cfg.agent_height - 0.03f;
    constexpr int kMaxLevels = 32;
    for (int l = 0; l < kMaxLevels; ++l) {
      const float y = y0 + span * static_cast<float>(l) / static_cast<float>(steps);
      if (y > y1 + 1e-4f) break;
      levels.push_back(y);
    }
    auto mark = [&](const Eigen::Vector3f& p) {
      const Eigen::Vector2i c = g.cell_of(p.x(), p.z());
      if (!g.in_bounds(c.x(), c.y())) return;
      const std::size_t idx = static_cast<std::size_t>(g.index(c.x(), c.y()));
      if (g.states_[idx] == CellState::Void) return;
      const float dy = p.y() - g.floor_y_[idx];
      if (dy > cfg.max_climb && dy < cfg.agent_height) g.states_[idx] = CellState::Blocked;
    };
    // Thickest solid whose inside the rays fill: walls, cabinets, beds. A longer span between
    // an entry and an exit is more likely a ray that left the house through an unscanned wall.
    constexpr float kMaxSolidSpan = 3.0f;
    auto trace = [&](const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float len) {
      float t = 0.0f, entered = -1.0f;
      for (int k = 0; k < 4096; ++k) {
        const RayHit h = rays.intersect(origin, dir, t, len);
        if (!h.hit) break;
        // A hit lies on a cell boundary when faces sit on the grid (maps, box walls): mark the
        // cell on the solid side of the face, a quarter cell on along the ray where it enters a
        // solid (a front face) and back along it where it leaves. Marking the point itself put
        // the leaving faces' marks in the free cell beyond: walls a cell thicker on +x and +z.
        const float inward = h.front_face ? 0.25f * cs : -0.25f * cs;
        mark(origin + (h.t + inward) * dir);
        if (h.front_face) {
          entered = h.t;
        } else {
          // Leaving a solid the ray entered: its inside is blocked too (a tall block's floor
          // would otherwise be an island enclosed by its faces).
          if (entered >= 0.0f && h.t - entered <= kMaxSolidSpan)
            for (float u = entered + 0.5f * cs; u < h.t; u += 0.5f * cs) mark(origin + u * dir);
          entered = -1.0f;
        }
        t = h.t + 1e-4f;
      }
    };
    const float len_x = static_cast<float>(g.width_) * cs, len_z = static_cast<float>(g.height_) * cs;
    for (float y : levels) {
      for (int j = 0; j < g.height_; ++j)
        trace(Eigen::Vector3f(g.origin_.x(), y, g.origin_.y() + (static_cast<float>(j) + 0.5f) * cs),
              Eigen::Vector3f(1, 0, 0), len_x);
      for (int i = 0; i < g.width_; ++i)
        trace(Eigen::Vector3f(g.origin_.x() + (static_cast<float>(i) + 0.5f) * cs, y, g.origin_.y()),
              Eigen::Vector3f(0, 0, 1), len_z);
    }
  }
}

}  // namespace fn::sim
