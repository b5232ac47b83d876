#include "feudalnav/actors/agent/memory_proxy_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <queue>

namespace fn::agent {

void MemoryProxyMap::clear() {
  clusters_.clear();
  layout_.resize(0, 2);
}

int MemoryProxyMap::add(const Eigen::VectorXf& f) {
  int best = -1;
  double best_mse = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < clusters_.size(); ++i) {
    const double mse = double((clusters_[i].centre - f).squaredNorm()) / double(f.size());
    if (mse < best_mse) best_mse = mse, best = int(i);
  }
  if (best >= 0 && (best_mse < config_.alpha || int(clusters_.size()) >= config_.max_clusters)) {
    Cluster& c = clusters_[std::size_t(best)];
    ++c.count;
    c.centre += (f - c.centre) / float(c.count);
    return best;
  }
  clusters_.push_back({f, 1});
  relayout();
  return int(clusters_.size()) - 1;
}

void MemoryProxyMap::relayout() {
  const int n = int(clusters_.size());
  Eigen::MatrixXd points(n, clusters_[0].centre.size());
  for (int i = 0; i < n; ++i) points.row(i) = clusters_[std::size_t(i)].centre.cast<double>().transpose();
  Eigen::MatrixX2d next = isomap_2d(points, config_.neighbours);
  layout_ = layout_.rows() >= 2 ? align_to(next, layout_) : next;
}

double MemoryProxyMap::radius(int count) const {
  return std::min(config_.radius_max, config_.radius_min + config_.radius_per_sqrt_count * std::sqrt(double(count)));
}

std::vector<std::uint8_t> MemoryProxyMap::draw() const {
  cv::Mat image = cv::Mat::zeros(config_.map_height, config_.map_width, CV_8UC3);
  if (!clusters_.empty()) {
    const Eigen::Vector2d lo = layout_.colwise().minCoeff(), hi = layout_.colwise().maxCoeff();
    const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-9});
    const double usable = std::max(1, std::min(config_.map_width, config_.map_height) - 2 * config_.margin);
    const double scale = usable / span;
    const Eigen::Vector2d mid = (lo + hi) / 2;
    for (std::size_t i = 0; i < clusters_.size(); ++i) {
      const Eigen::Vector2d p = (layout_.row(long(i)).transpose() - mid) * scale;
      std::uint8_t c[3];
      cluster_colour(int(i), c);
      cv::circle(image, cv::Point(int(std::lround(config_.map_width / 2.0 + p.x())), int(std::lround(config_.map_height / 2.0 + p.y()))),
                 int(std::lround(radius(clusters_[i].count))), cv::Scalar(c[0], c[1], c[2]), cv::FILLED, cv::LINE_8);
    }
  }
  return std::vector<std::uint8_t>(image.data, image.data + image.total() * 3);
}

Eigen::MatrixX2d isomap_2d(const Eigen::MatrixXd& points, int neighbours) {
  const int n = int(points.rows());
  Eigen::MatrixX2d out = Eigen::MatrixX2d::Zero(n, 2);
  if (n < 2) return out;
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d(i, j) = (points.row(i) - points.row(j)).norm();
  // Symmetric k-NN graph, then Dijkstra from every node.
  const int k = std::min(std::max(1, neighbours), n - 1);
  std::vector<std::vector<std::pair<int, double>>> edges(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) order[std::size_t(j)] = j;
    std::partial_sort(order.begin(), order.begin() + k + 1, order.end(),
                      [&](int a, int b) { return d(i, a) < d(i, b) || (d(i, a) == d(i, b) && a < b); });
    for (int m = 0; m <= k; ++m) {
      const int j = order[std::size_t(m)];
      if (j == i) continue;
      edges[std::size_t(i)].push_back({j, d(i, j)});
      edges[std::size_t(j)].push_back({i, d(i, j)});
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd g = Eigen::MatrixXd::Constant(n, n, inf);
  for (int s = 0; s < n; ++s) {
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    g(s, s) = 0;
    queue.push({0, s});
    while (!queue.empty()) {
      auto [dist, u] = queue.top();
      queue.pop();
      if (dist > g(s, u)) continue;
      for (auto [v, w] : edges[std::size_t(u)])
        if (dist + w < g(s, v)) g(s, v) = dist + w, queue.push({dist + w, v});
    }
  }
  double largest = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (std::isfinite(g(i, j))) largest = std::max(largest, g(i, j));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!std::isfinite(g(i, j))) g(i, j) = 1.5 * std::max(largest, 1e-9);
  // Classical MDS: B = -1/2 J G^2 J, top two eigenvectors scaled by sqrt(eigenvalue).
  const Eigen::MatrixXd sq = g.array().square().matrix();
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / n);
  const Eigen::MatrixXd b = -0.5 * j * sq * j;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b);
  for (int c = 0; c < 2; ++c) {
    const int idx = n - 1 - c;  // eigenvalues ascend
    const double lambda = std::max(0.0, eig.eigenvalues()(idx));
    Eigen::VectorXd v = eig.eigenvectors().col(idx);
    // Fix the eigenvector's sign (it is arbitrary): largest-magnitude entry positive.
    Eigen::Index at = 0;
    v.cwiseAbs().maxCoeff(&at);
    if (v(at) < 0) v = -v;
    out.col(c) = v * std::sqrt(lambda);
  }
  return out;
}

Eigen::MatrixX2d align_to(const Eigen::MatrixX2d& next, const Eigen::MatrixX2d& prev) {
  const long m = std::min(prev.rows(), next.rows());
  if (m < 2) return next;
  const Eigen::MatrixX2d a = next.topRows(m), b = prev.topRows(m);
  const Eigen::RowVector2d ca = a.colwise().mean(), cb = b.colwise().mean();
  const Eigen::MatrixX2d a0 = a.rowwise() - ca, b0 = b.rowwise() - cb;
  const double na = a0.squaredNorm();
  if (na < 1e-18) return next.rowwise() - ca + cb;
  // Closed-form 2-D Procrustes: the best rotation, or reflection then rotation
  // (MDS may mirror), maximises trace(R^T M) with M = A0^T B0.
  const Eigen::Matrix2d cross = a0.transpose() * b0;
  const double rot = std::hypot(cross(0, 0) + cross(1, 1), cross(0, 1) - cross(1, 0));
  const double ref = std::hypot(cross(0, 0) - cross(1, 1), cross(0, 1) + cross(1, 0));
  Eigen::Matrix2d f = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d mf = cross;
  if (ref > rot) {
    f(1, 1) = -1;
    mf = f * cross;
  }
  const double theta = std::atan2(mf(0, 1) - mf(1, 0), mf(0, 0) + mf(1, 1));
  Eigen::Matrix2d rotation;
  rotation << std::cos(theta), std::sin(theta), -std::sin(theta), std::cos(theta);
  const Eigen::Matrix2d r = f * rotation;
  const double s = std::max(rot, ref) / na;
  return ((next.rowwise() - ca) * r * s).rowwise() + cb;
}

void cluster_colour(int index, std::uint8_t rgb[3]) {
  // Hues one degree apart visited in a golden-angle order (137 is coprime
  // with 360), so consecutive clusters differ strongly and the first 360
  // are all distinct; full saturation and value.
  const int hue = int((long(index) * 137) % 360);
  // 8-bit HSV holds only 180 hues: convert in float.
  cv::Mat out;
  cv::Mat hsvf(1, 1, CV_32FC3, cv::Scalar(float(hue), 1.0f, 1.0f));
  cv::cvtColor(hsvf, out, cv::COLOR_HSV2RGB);
  const cv::Vec3f c = out.at<cv::Vec3f>(0, 0);
  for (int i = 0; i < 3; ++i) rgb[i] = std::uint8_t(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
}

}  // namespace fn::agent
