// Storeys from standing heights: a height histogram over sampled columns, its
// peaks taken greedily by area.
#include "feudalnav/sim/floors.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

#include "feudalnav/sim/raycast.hpp"
#include "nav_columns.hpp"
#include "recast_columns.hpp"

namespace fn::sim {

namespace {

/// Height of a level's window either side of its peak: NRNS's same-floor tolerance.
constexpr float kLevelWindow = 0.35f;
constexpr float kBin = 0.05f;

}  // namespace

std::vector<FloorLevel> find_floor_levels(const RayScene& rays, const NavGridConfig& cfg) {
  Eigen::Vector3f lo, hi;
  rays.scene().bounds(lo, hi);
  if (!(lo.x() <= hi.x())) return {};
  const float step = std::max(cfg.cell_size, 0.1f);
  const int bins = static_cast<int>(std::ceil((hi.y() - lo.y()) / kBin)) + 3;
  const float y0 = lo.y() - kBin;
  std::vector<double> area(static_cast<std::size_t>(bins), 0.0), covered(area), sum_y(area);
  auto count = [&](float stand, double cell_area, bool is_covered) {
    const int b = std::clamp(static_cast<int>((stand - y0) / kBin), 0, bins - 1);
    area[static_cast<std::size_t>(b)] += cell_area;
    sum_y[static_cast<std::size_t>(b)] += cell_area * stand;
    if (is_covered) covered[static_cast<std::size_t>(b)] += cell_area;
  };
  if (cfg.surface == WalkableSurface::Recast) {
    // Every heightfield column, at the grid's own cells: the walkable span tops.
    const float cs = cfg.cell_size;
    const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / cs)) + 1;
    const int h = static_cast<int>(std::ceil((hi.z() - lo.z()) / cs)) + 1;
    if (static_cast<double>(w) * h > 64e6)
      throw std::runtime_error("scene '" + rays.scene().name + "' spans " + std::to_string(hi.x() - lo.x()) + " x " +
                               std::to_string(hi.z() - lo.z()) + " m: more than 64M cells of " + std::to_string(cs) +
                               " m (a corrupt or mis-scaled scene, or use a larger cell size)");
    const detail::RecastColumns columns(rays, cfg, Eigen::Vector2f(lo.x(), lo.z()), w, h);
    std::vector<detail::SpanSurface> spans;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        columns.surfaces(i, j, spans);
        for (const detail::SpanSurface& s : spans)
          if (s.walkable) count(s.y, static_cast<double>(cs) * cs, s.covered);
      }
  } else {
    const detail::ColumnProbe probe(rays, cfg);
    std::vector<detail::ColumnHit> hits;
    const double cell_area = static_cast<double>(step) * step;
    for (float z = lo.z() + 0.5f * step; z < hi.z(); z += step)
      for (float x = lo.x() + 0.5f * step; x < hi.x(); x += step) {
        probe.hits(x, z, hits);
        for (const detail::ColumnHit& h : hits) {
          if (!h.walkable || probe.head_blocked(hits, h.y)) continue;
          const float stand = probe.stand_on(hits, h.y);
          if (stand != h.y) continue;  // a rug on this floor: counted once, at the rug
          count(stand, cell_area, detail::ColumnProbe::covered(hits, stand, cfg.agent_height));
        }
      }
  }
  std::vector<char> alive(static_cast<std::size_t>(bins), 1);
  const int window = static_cast<int>(std::lround(kLevelWindow / kBin));
  std::vector<FloorLevel> levels;
  for (;;) {
    int peak = -1;
    for (int b = 0; b < bins; ++b)
      if (alive[static_cast<std::size_t>(b)] && area[static_cast<std::size_t>(b)] > 0 &&
          (peak < 0 || area[static_cast<std::size_t>(b)] > area[static_cast<std::size_t>(peak)]))
        peak = b;
    if (peak < 0) break;
    double a = 0, c = 0, sy = 0;
    for (int b = std::max(0, peak - window); b <= std::min(bins - 1, peak + window); ++b)
      if (alive[static_cast<std::size_t>(b)]) {
        a += area[static_cast<std::size_t>(b)];
        c += covered[static_cast<std::size_t>(b)];
        sy += sum_y[static_cast<std::size_t>(b)];
      }
    if (a < kMinFloorLevelArea) break;  // the largest peak left is too small: so are the rest
    FloorLevel level;
    level.y = static_cast<float>(std::round(sy / a * 1000.0) / 1000.0) + 0.0f;  // to the mm; never -0
    level.area_m2 = static_cast<float>(a);
    level.covered_share = static_cast<float>(c / a);
    levels.push_back(level);
    // Everything within agent_height belongs to this level (furniture tops, a sunken room).
    for (int b = 0; b < bins; ++b)
      if (std::abs(y0 + (static_cast<float>(b) + 0.5f) * kBin - level.y) < cfg.agent_height)
        alive[static_cast<std::size_t>(b)] = 0;
  }
  std::sort(levels.begin(), levels.end(), [](const FloorLevel& p, const FloorLevel& q) { return p.y < q.y; });
  return levels;
}

std::vector<FloorLevel> default_floors(const std::vector<FloorLevel>& levels) {
  std::vector<FloorLevel> floors;
  for (const FloorLevel& l : levels)
    if (l.indoor()) floors.push_back(l);
  if (floors.empty() && !levels.empty()) floors.push_back(levels.front());
  return floors;
}

NavGridConfig floor_config(const std::vector<FloorLevel>& levels, float y, const NavGridConfig& base) {
  NavGridConfig cfg = base;
  cfg.floor_level.reset();
  if (levels.empty()) return cfg;
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < levels.size(); ++k)
    if (std::abs(levels[k].y - y) < std::abs(levels[nearest].y - y)) nearest = k;
  const auto indoor = std::count_if(levels.begin(), levels.end(), [](const FloorLevel& l) { return l.indoor(); });
  if (indoor <= 1 && nearest == 0 && !base.band_every_storey) return cfg;
  cfg.floor_level = levels[nearest].y;
  return cfg;
}

FloorGrids::FloorGrids(std::shared_ptr<const RayScene> rays, const NavGridConfig& base)
    : rays_(std::move(rays)), base_(base) {
  base_.floor_level.reset();
}

const std::vector<FloorLevel>& FloorGrids::levels_locked() const {
  if (!have_levels_) {
    levels_ = find_floor_levels(*rays_, base_);
    have_levels_ = true;
  }
  return levels_;
}

const NavGrid& FloorGrids::grid_locked(const NavGridConfig& cfg) const {
  const long key = cfg.floor_level ? std::lround(*cfg.floor_level * 1000.0f) : LONG_MIN;
  auto& slot = grids_[key];
  if (!slot) slot = std::make_unique<NavGrid>(NavGrid::build(*rays_, cfg));
  return *slot;
}

const std::vector<FloorLevel>& FloorGrids::levels() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return levels_locked();
}

const NavGrid& FloorGrids::at(float y) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return grid_locked(floor_config(levels_locked(), y, base_));
}

const NavGrid& FloorGrids::lowest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& levels = levels_locked();
  return grid_locked(floor_config(levels, levels.empty() ? 0.0f : levels.front().y, base_));
}

}  // namespace fn::sim
