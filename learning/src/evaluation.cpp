#include "feudalnav/learning/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "feudalnav/actors/agent/net_input.hpp"
#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_io.hpp"

namespace fn::learning {

std::vector<float> encode_frames(const nets::Net& encoder, const FrameSet& set) {
  const auto& s = encoder.spec();
  if (s.input_width != set.width || s.input_height != set.height)
    throw std::invalid_argument("encoder input " + std::to_string(s.input_width) + "x" + std::to_string(s.input_height) +
                                " but frames are " + std::to_string(set.width) + "x" + std::to_string(set.height));
  std::vector<float> out(set.size() * std::size_t(s.outputs));
  const int batch = 32;
  std::vector<float> in;
  for (std::size_t i = 0; i < set.size(); i += batch) {
    std::vector<int> rows;
    for (std::size_t k = i; k < std::min(set.size(), i + batch); ++k) rows.push_back(int(k));
    in.resize(rows.size() * std::size_t(s.input_channels()) * set.plane());
    fill_variant(set, s.variant, rows, in.data());
    encoder.forward(in.data(), int(rows.size()), out.data() + i * std::size_t(s.outputs));
  }
  return out;
}

void build_maps(FrameSet& set, const std::vector<float>& features, int dims, const agent::MpmConfig& config) {
  set.map.assign(set.size() * 3 * set.plane(), 0);
  std::vector<float> planes;
  std::vector<std::uint8_t> dummy_rgb(std::size_t(config.map_width) * config.map_height * 3, 0);
  for (std::size_t t = 0; t < set.trajectories.size(); ++t) {
    agent::MemoryProxyMap mpm(config);
    const std::size_t end = t + 1 < set.first.size() ? std::size_t(set.first[t + 1]) : set.size();
    for (std::size_t i = std::size_t(set.first[t]); i < end; ++i) {
      mpm.add(Eigen::Map<const Eigen::VectorXf>(features.data() + i * std::size_t(dims), dims));
      const std::vector<std::uint8_t> img = mpm.draw();
      // The agent's path: the map image resized to the network's input by append_frame.
      planes.clear();
      agent::append_frame(img.data(), nullptr, config.map_width, config.map_height, nullptr, 0, 0, 3, set.width,
                          set.height, planes);
      for (std::size_t k = 0; k < planes.size(); ++k) set.map[i * 3 * set.plane() + k] = std::uint8_t(std::lround(planes[k] * 255));
    }
  }
}

std::vector<int> trajectory_frames(const FrameSet& set, int t, int max_frames) {
  const int start = set.first[std::size_t(t)];
  const int end = t + 1 < int(set.first.size()) ? set.first[std::size_t(t) + 1] : int(set.size());
  const int n = end - start, stride = std::max(1, (n + max_frames - 1) / std::max(1, max_frames));
  std::vector<int> out;
  for (int i = start; i < end; i += stride) out.push_back(i);
  return out;
}

std::vector<float> geodesic_matrix(const FrameSet& set, const std::vector<int>& frames) {
  if (frames.empty()) return {};
  const auto& traj = set.trajectories[std::size_t(set.trajectory[std::size_t(frames[0])])];
  const auto scene = std::make_shared<const sim::RayScene>(sim::load_scene(sim::scene_spec_for(traj.env_name)));
  const sim::NavGrid grid = sim::NavGrid::build(*scene);
  const std::size_t n = frames.size();
  std::vector<float> m(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const sim::GeodesicField field(grid, set.position[std::size_t(frames[i])]);
    for (std::size_t j = 0; j < n; ++j) {
      float d = field.distance(set.position[std::size_t(frames[j])]);
      if (!std::isfinite(d)) d = (set.position[std::size_t(frames[i])] - set.position[std::size_t(frames[j])]).norm();
      m[i * n + j] = d;
    }
  }
  for (std::size_t i = 0; i < n; ++i)  // symmetric: average the two directions' marching error
    for (std::size_t j = i + 1; j < n; ++j) m[i * n + j] = m[j * n + i] = 0.5f * (m[i * n + j] + m[j * n + i]);
  return m;
}

std::vector<float> feature_matrix(const std::vector<float>& features, int dims, const std::vector<int>& frames) {
  const std::size_t n = frames.size();
  std::vector<float> m(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const float* a = features.data() + std::size_t(frames[i]) * std::size_t(dims);
      const float* b = features.data() + std::size_t(frames[j]) * std::size_t(dims);
      double s = 0;
      for (int k = 0; k < dims; ++k) s += double(a[k] - b[k]) * double(a[k] - b[k]);
      m[i * n + j] = float(s / dims);
    }
  return m;
}

namespace {
std::vector<double> ranks(const std::vector<float>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j);
    i = j + 1;
  }
  return r;
}
}  // namespace

double spearman(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size() || a.size() < 2) throw std::invalid_argument("spearman needs two samples of equal size >= 2");
  const auto ra = ranks(a), rb = ranks(b);
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / ra.size(), mb = std::accumulate(rb.begin(), rb.end(), 0.0) / rb.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i)
    sab += (ra[i] - ma) * (rb[i] - mb), saa += (ra[i] - ma) * (ra[i] - ma), sbb += (rb[i] - mb) * (rb[i] - mb);
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

void write_matrices_png(const std::string& file, const std::vector<std::vector<float>>& matrices, int n,
                        const std::vector<std::string>& titles) {
  const int cell = std::max(1, 240 / std::max(1, n)), side = cell * n, pad = 12, title_h = 26;
  cv::Mat canvas(side + title_h + pad, int(matrices.size()) * (side + pad) + pad, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t m = 0; m < matrices.size(); ++m) {
    const auto& v = matrices[m];
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    cv::Mat gray(n, n, CV_8UC1);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        gray.at<std::uint8_t>(i, j) = std::uint8_t(std::lround(255.0 * (v[std::size_t(i * n + j)] - *lo) / std::max(1e-9f, *hi - *lo)));
    cv::Mat colour, big;
    cv::applyColorMap(gray, colour, cv::COLORMAP_VIRIDIS);
    cv::resize(colour, big, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
    const int x = pad + int(m) * (side + pad);
    big.copyTo(canvas(cv::Rect(x, title_h, side, side)));
    // A long title is drawn smaller so that it stays over its own panel.
    const std::string title = m < titles.size() ? titles[m] : "";
    int baseline = 0;
    const int wide = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width;
    const double scale = wide > side ? 0.45 * side / wide : 0.45;
    cv::putText(canvas, title, {x, 18}, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(file, canvas)) throw std::runtime_error(file + ": cannot write PNG");
}

std::vector<float> predict_clicks(const nets::Net& waynet, const FrameSet& set, const std::vector<int>& rows) {
  const auto& s = waynet.spec();
  if (s.input_width != set.width || s.input_height != set.height)
    throw std::invalid_argument("WayNet input size differs from the frames'");
  std::vector<float> out(rows.size() * 2), in;
  for (std::size_t i = 0; i < rows.size(); i += 32) {
    const std::vector<int> part(rows.begin() + long(i), rows.begin() + long(std::min(rows.size(), i + 32)));
    in.resize(part.size() * std::size_t(s.input_channels()) * set.plane());
    fill_variant(set, s.variant, part, in.data());
    waynet.forward(in.data(), int(part.size()), out.data() + 2 * i);
  }
  return out;
}

int cell_index(float x, float y, int width, int height) { return agent::grid_choice(x, y, width, height) + 1; }

const char* cell_name(int index) {
  static const char* const names[kGridCells] = {"no action", "left + forward", "forward", "right + forward",
                                                "turn left", "turn right"};
  return index >= 0 && index < kGridCells ? names[index] : "?";
}

std::string cell_confusion_markdown(const ClickScore& score) {
  std::string out = "| demonstrated \\ predicted |";
  for (int p = 0; p < kGridCells; ++p) out += std::string(" ") + cell_name(p) + " |";
  out += " frames |\n|---|";
  for (int p = 0; p < kGridCells; ++p) out += "---|";
  out += "---|\n";
  for (int d = 0; d < kGridCells; ++d) {
    int n = 0;
    for (int p = 0; p < kGridCells; ++p) n += score.cells[std::size_t(d)][std::size_t(p)];
    if (n == 0) continue;
    out += std::string("| ") + cell_name(d) + " |";
    for (int p = 0; p < kGridCells; ++p) {
      char cell[32];
      std::snprintf(cell, sizeof cell, " %.1f |", 100.0 * score.cells[std::size_t(d)][std::size_t(p)] / n);
      out += cell;
    }
    out += " " + std::to_string(n) + " |\n";
  }
  return out;
}

ClickScore score_clicks(const FrameSet& set, const std::vector<int>& rows, const std::vector<float>& p) {
  ClickScore s;
  std::vector<double> err;
  const float W = float(set.image_width), H = float(set.image_height);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const float tx = set.click[2 * std::size_t(rows[i])] * W, ty = set.click[2 * std::size_t(rows[i]) + 1] * H;
    const float px = p[2 * i] * W, py = p[2 * i + 1] * H;
    err.push_back(std::hypot(px - tx, py - ty));
    ++s.cells[std::size_t(cell_index(tx, ty, int(W), int(H)))][std::size_t(cell_index(px, py, int(W), int(H)))];
  }
  s.samples = int(rows.size());
  if (err.empty()) return s;
  s.mean_px = std::accumulate(err.begin(), err.end(), 0.0) / double(err.size());
  std::nth_element(err.begin(), err.begin() + long(err.size() / 2), err.end());
  s.median_px = err[err.size() / 2];
  int same = 0;  // each cell has its own actions, so the same cell is the same actions
  for (int c = 0; c < kGridCells; ++c) same += s.cells[std::size_t(c)][std::size_t(c)];
  s.same_cell = double(same) / double(rows.size());
  return s;
}

void write_clicks_png(const std::string& file, const FrameSet& set, const std::vector<int>& rows, const std::vector<float>& p,
                      int columns, const std::string& title) {
  const int tile_w = 320, tile_h = 240, pad = 6, title_h = 28;
  const int n = int(rows.size()), cols = std::max(1, std::min(columns, n)), lines = (n + cols - 1) / cols;
  cv::Mat canvas(title_h + lines * (tile_h + pad) + pad, cols * (tile_w + pad) + pad, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(canvas, title, {pad, 19}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  for (int k = 0; k < n; ++k) {
    const std::size_t i = std::size_t(rows[std::size_t(k)]);
    const int t = set.trajectory[i];
    const LavnImages im = load_frame(set.trajectories[std::size_t(t)], i - std::size_t(set.first[std::size_t(t)]));
    cv::Mat bgr;
    cv::cvtColor(cv::Mat(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.rgb.data())), bgr, cv::COLOR_RGB2BGR);
    cv::Mat tile;
    cv::resize(bgr, tile, cv::Size(tile_w, tile_h), 0, 0, cv::INTER_AREA);
    const cv::Scalar grid(255, 255, 255);
    cv::line(tile, {int(0.4 * tile_w), 0}, {int(0.4 * tile_w), tile_h}, grid, 1);
    cv::line(tile, {int(0.6 * tile_w), 0}, {int(0.6 * tile_w), tile_h}, grid, 1);
    cv::line(tile, {0, int(0.8 * tile_h)}, {tile_w, int(0.8 * tile_h)}, grid, 1);
    const cv::Point truth(int(set.click[2 * i] * tile_w), int(set.click[2 * i + 1] * tile_h));
    const cv::Point pred(int(p[2 * std::size_t(k)] * tile_w), int(p[2 * std::size_t(k) + 1] * tile_h));
    cv::circle(tile, truth, 7, {0, 200, 0}, 2, cv::LINE_AA);
    cv::drawMarker(tile, pred, {0, 0, 255}, cv::MARKER_CROSS, 14, 2, cv::LINE_AA);
    tile.copyTo(canvas(cv::Rect(pad + (k % cols) * (tile_w + pad), title_h + (k / cols) * (tile_h + pad), tile_w, tile_h)));
  }
  if (!cv::imwrite(file, canvas)) throw std::runtime_error(file + ": cannot write PNG");
}

}  // namespace fn::learning
