// Second-order fast marching on the navigation grid.
#include "feudalnav/sim/geodesic.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

namespace fn::sim {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
enum : unsigned char { kFar = 0, kTrial = 1, kKnown = 2 };
}  // namespace

GeodesicField::GeodesicField(const NavGrid& grid, const Eigen::Vector3f& goal, float snap_distance)
    : grid_(&grid), goal_(goal), snap_distance_(snap_distance) {
  const int w = grid.width(), hgt = grid.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(std::max(hgt, 0));
  t_.assign(n, kInf);
  const auto snapped = grid.snap(goal, snap_distance);
  if (!snapped || n == 0) return;
  goal_ = *snapped;
  goal_valid_ = true;
  const float h = grid.cell_size();
  std::vector<unsigned char> state(n, kFar);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;

  const Eigen::Vector2i gc = grid.cell_of(goal_.x(), goal_.z());
  const int island = grid.island_of_cell(gc.x(), gc.y());
  // Seed: exact Euclidean distance at the goal cell and its 8 neighbours (same island).
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int i = gc.x() + di, j = gc.y() + dj;
      if (!grid.navigable_cell(i, j) || grid.island_of_cell(i, j) != island) continue;
      const Eigen::Vector3f c = grid.cell_center(i, j);
      const int k = grid.index(i, j);
      t_[static_cast<std::size_t>(k)] = std::hypot(c.x() - goal_.x(), c.z() - goal_.z());
      state[static_cast<std::size_t>(k)] = kTrial;
      heap.push({t_[static_cast<std::size_t>(k)], k});
    }

  auto known = [&](int i, int j) -> float {
    if (!grid.in_bounds(i, j)) return kInf;
    const std::size_t k = static_cast<std::size_t>(grid.index(i, j));
    return state[k] == kKnown ? t_[k] : kInf;
  };

  auto solve = [&](int i, int j) -> float {
    float alpha[2], value[2], first[2];
    int dims = 0;
    for (int axis = 0; axis < 2; ++axis) {
      const int ax = axis == 0 ? 1 : 0, az = axis == 0 ? 0 : 1;
      const float m1 = known(i - ax, j - az), p1 = known(i + ax, j + az);
      float t1, t2;
      if (m1 <= p1) {
        t1 = m1;
        t2 = known(i - 2 * ax, j - 2 * az);
      } else {
        t1 = p1;
        t2 = known(i + 2 * ax, j + 2 * az);
      }
      if (!std::isfinite(t1)) continue;
      first[dims] = t1;
      if (std::isfinite(t2) && t2 <= t1) {
        alpha[dims] = 2.25f;
        value[dims] = (4.0f * t1 - t2) / 3.0f;
      } else {
        alpha[dims] = 1.0f;
        value[dims] = t1;
      }
      ++dims;
    }
    if (dims == 0) return kInf;
    auto quadratic = [&](const float* a, const float* v) -> float {
      double A = 0, B = 0, C = -static_cast<double>(h) * h;
      for (int d = 0; d < dims; ++d) {
        A += a[d];
        B -= 2.0 * a[d] * v[d];
        C += static_cast<double>(a[d]) * v[d] * v[d];
      }
      const double disc = B * B - 4 * A * C;
      if (disc < 0) return kInf;
      const double t = (-B + std::sqrt(disc)) / (2 * A);
      for (int d = 0; d < dims; ++d)
        if (t < v[d] - 1e-6) return kInf;
      return static_cast<float>(t);
    };
    float t = quadratic(alpha, value);
    if (!std::isfinite(t)) {
      const float ones[2] = {1.0f, 1.0f};
      t = quadratic(ones, first);
    }
    if (!std::isfinite(t)) {
      t = first[0] + h;
      if (dims == 2) t = std::min(t, first[1] + h);
    }
    return t;
  };

  while (!heap.empty()) {
    const auto [tv, k] = heap.top();
    heap.pop();
    const std::size_t ks = static_cast<std::size_t>(k);
    if (state[ks] == kKnown || tv > t_[ks]) continue;
    state[ks] = kKnown;
    const int i = k % w, j = k / w;
    const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
    for (int q = 0; q < 4; ++q) {
      if (!grid.navigable_cell(ni[q], nj[q])) continue;
      const std::size_t m = static_cast<std::size_t>(grid.index(ni[q], nj[q]));
      if (state[m] == kKnown) continue;
      const float nt = solve(ni[q], nj[q]);
      if (nt < t_[m]) {
        t_[m] = nt;
        state[m] = kTrial;
        heap.push({nt, static_cast<int>(m)});
      }
    }
  }
}

float GeodesicField::at(int i, int j) const {
  return grid_->in_bounds(i, j) ? t_[static_cast<std::size_t>(grid_->index(i, j))] : kInf;
}

float GeodesicField::distance(const Eigen::Vector3f& p) const {
  if (!goal_valid_ || !p.allFinite()) return kInf;
  const float h = grid_->cell_size();
  const float dgoal = std::hypot(p.x() - goal_.x(), p.z() - goal_.z());
  Eigen::Vector3f q = p;
  float extra = 0.0f;
  if (!grid_->is_navigable(p.x(), p.z())) {
    const auto s = grid_->snap(p, snap_distance_);
    if (!s) return kInf;
    q = *s;
    extra = std::hypot(q.x() - p.x(), q.z() - p.z());
  }
  const Eigen::Vector2i qc = grid_->cell_of(q.x(), q.z());
  if (!std::isfinite(at(qc.x(), qc.y()))) return kInf;
  if (dgoal < 1.5f * h) return dgoal;
  const float fx = (q.x() - grid_->origin().x()) / h - 0.5f, fz = (q.z() - grid_->origin().y()) / h - 0.5f;
  const int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fz));
  const float ax = fx - static_cast<float>(i0), az = fz - static_cast<float>(j0);
  double sum = 0, wsum = 0;
  for (int dj = 0; dj <= 1; ++dj)
    for (int di = 0; di <= 1; ++di) {
      const float v = at(i0 + di, j0 + dj);
      if (!std::isfinite(v)) continue;
      const double wgt = (di ? ax : 1 - ax) * (dj ? az : 1 - az);
      sum += wgt * v;
      wsum += wgt;
    }
  // A geodesic is never shorter than the straight line; the discrete field can be, by a hair.
  const float v = wsum < 1e-6 ? at(qc.x(), qc.y()) : static_cast<float>(sum / wsum);
  return std::max(v + extra, dgoal);
}

Eigen::Vector2f GeodesicField::descent_direction(const Eigen::Vector3f& p) const {
  const float d = 0.5f * grid_->cell_size();
  const float c = distance(p);
  if (!std::isfinite(c)) return {0, 0};
  auto diff = [&](const Eigen::Vector3f& e) -> float {
    const float a = distance(p + e), b = distance(p - e);
    if (std::isfinite(a) && std::isfinite(b)) return (a - b) / (2 * d);
    if (std::isfinite(a)) return (a - c) / d;
    if (std::isfinite(b)) return (c - b) / d;
    return 0.0f;
  };
  Eigen::Vector2f g(diff(Eigen::Vector3f(d, 0, 0)), diff(Eigen::Vector3f(0, 0, d)));
  const float nrm = g.norm();
  if (!(nrm > 1e-9f)) return {0, 0};
  return -g / nrm;
}

float geodesic_distance(const NavGrid& grid, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return GeodesicField(grid, b).distance(a);
}

}  // namespace fn::sim
