// Geodesic distance on a NavGrid: a distance field to one goal computed by
// second-order fast marching (Sethian's upwind scheme on the 4-neighbour
// stencil, falling back to first order where the second upwind cell is
// missing), seeded with exact Euclidean distances around the goal point.
// Distances are metres along the navigable area; unreachable = +infinity.
// A field is immutable once built and keeps a pointer to its grid (which must outlive it).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "feudalnav/sim/navigation.hpp"

namespace fn::sim {

class GeodesicField {
 public:
  /// Distance field to `goal`. If the goal is not navigable it is snapped to
  /// the nearest navigable cell within `snap_distance`; if none, every distance is infinite.
  GeodesicField(const NavGrid& grid, const Eigen::Vector3f& goal, float snap_distance = 0.5f);

  /// Distance from world point p to the goal: bilinear over the finite
  /// neighbouring cells of p, plus p's offset when p is off-grid within snap_distance.
  /// +infinity when unreachable.
  float distance(const Eigen::Vector3f& p) const;
  /// Distance at a cell centre (+infinity if unreachable or not navigable).
  float at(int i, int j) const;
  /// Unit direction (x, z) of steepest descent at p (towards the goal), zero if none.
  Eigen::Vector2f descent_direction(const Eigen::Vector3f& p) const;

  const Eigen::Vector3f& goal() const { return goal_; }  ///< the (snapped) goal
  bool goal_valid() const { return goal_valid_; }
  const NavGrid& grid() const { return *grid_; }

 private:
  const NavGrid* grid_;
  Eigen::Vector3f goal_;
  bool goal_valid_ = false;
  float snap_distance_;
  std::vector<float> t_;
};

/// Geodesic distance between two points (+infinity if not connected).
float geodesic_distance(const NavGrid& grid, const Eigen::Vector3f& a, const Eigen::Vector3f& b);

constexpr float kUnreachable = std::numeric_limits<float>::infinity();

}  // namespace fn::sim
