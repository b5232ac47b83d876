// The memory proxy map (MPM) of the high-level manager, without the actor
// around it, so that each rule can be tested on crafted features:
//   - clustering: an observation's features join the nearest cluster centre
//     (mean squared error) when the MSE is below alpha, else start a cluster;
//     a centre is the running mean of its members;
//   - layout: Isomap of the centres to 2-D (k-nearest-neighbour graph,
//     shortest paths, classical MDS), recomputed when a cluster is added and
//     aligned to the previous layout (similarity Procrustes on the clusters
//     both layouts share), so the map does not jump or mirror as it grows;
//   - drawing: a disc per centre whose radius grows with the square root of
//     its count, in a colour unique to the cluster, on a black 3-channel image.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fn::agent {

struct MpmConfig {
  double alpha = 300;       ///< MSE under which features join the nearest cluster
  int neighbours = 5;       ///< k of Isomap's neighbour graph
  int max_clusters = 360;   ///< past this, features join the nearest cluster whatever the MSE
  int map_width = 128, map_height = 96;
  double radius_min = 2.0;  ///< disc radius of a one-observation cluster, pixels
  double radius_per_sqrt_count = 1.0;
  double radius_max = 12.0;
  int margin = 8;           ///< pixels between the layout's bounding box and the image border
};

struct Cluster {
  Eigen::VectorXf centre;
  int count = 0;
};

class MemoryProxyMap {
 public:
  explicit MemoryProxyMap(MpmConfig config) : config_(config) {}
  void clear();
  /// Adds one observation's features; returns the index of its cluster.
  int add(const Eigen::VectorXf& features);
  const std::vector<Cluster>& clusters() const { return clusters_; }
  /// 2-D layout of the centres (one row per cluster), in layout units.
  const Eigen::MatrixX2d& layout() const { return layout_; }
  /// The map image: map_height x map_width x 3 bytes, RGB.
  std::vector<std::uint8_t> draw() const;
  /// Disc radius of a cluster of `count` observations.
  double radius(int count) const;

 private:
  void relayout();
  MpmConfig config_;
  std::vector<Cluster> clusters_;
  Eigen::MatrixX2d layout_;
};

/// Classical Isomap of `points` (one per row) to 2-D with a k-NN graph;
/// disconnected parts are joined at 1.5 x the largest finite distance.
Eigen::MatrixX2d isomap_2d(const Eigen::MatrixXd& points, int neighbours);

/// `next` moved by the similarity (rotation or reflection, uniform scale,
/// translation) that best maps its first prev.rows() rows onto `prev`.
Eigen::MatrixX2d align_to(const Eigen::MatrixX2d& next, const Eigen::MatrixX2d& prev);

/// The colour of cluster `index`: distinct for every index below 360 (RGB).
void cluster_colour(int index, std::uint8_t rgb[3]);

}  // namespace fn::agent
