// Poster, window, rug and book textures drawn with OpenCV primitives.
#include "cv_texture.hpp"
#include "procedural_textures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "rng.hpp"

namespace fn::sim::detail {

namespace {

cv::Scalar random_colour(Rng& r, int lo = 0, int hi = 255) {
  return cv::Scalar(r.integer(lo, hi), r.integer(lo, hi), r.integer(lo, hi));
}

/// A palette of 5 colours from a random hue family plus black/white accents.
std::vector<cv::Scalar> palette(Rng& r) {
  std::vector<cv::Scalar> p;
  const int base = r.integer(0, 179);
  for (int i = 0; i < 5; ++i) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((base + i * r.integer(20, 60)) % 180, r.integer(90, 255), r.integer(70, 255)));
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const auto c = bgr.at<cv::Vec3b>(0, 0);
    p.emplace_back(c[0], c[1], c[2]);
  }
  p.emplace_back(20, 20, 20);
  p.emplace_back(240, 240, 235);
  return p;
}

std::string random_word(Rng& r) {
  static const char* syll[] = {"KA", "RO", "MI", "ZE", "TU", "VOX", "LAN", "QI", "BEX", "NOR", "SUL", "DA", "FY", "GRO"};
  std::string w;
  const int n = r.integer(1, 3);
  for (int i = 0; i < n; ++i) w += syll[r.integer(0, 13)];
  return w;
}


cv::Size sized(float aspect, int long_side) {
  aspect = std::clamp(aspect, 0.25f, 4.0f);
  if (aspect >= 1.0f) return {long_side, std::max(16, static_cast<int>(long_side / aspect))};
  return {std::max(16, static_cast<int>(long_side * aspect)), long_side};
}

}  // namespace

Texture make_poster(std::uint64_t seed, float aspect) {
  Rng r(seed * 7919 + 17);
  const cv::Size sz = sized(aspect, 256);
  const auto pal = palette(r);
  cv::Mat img(sz, CV_8UC3, pal[r.integer(0, 6)]);
  const int style = r.integer(0, 3);
  const int W = sz.width, H = sz.height;
  if (style == 0) {  // Mondrian-like grid of blocks
    for (int i = 0; i < 14; ++i) {
      cv::Point a(r.integer(0, W), r.integer(0, H)), b(r.integer(0, W), r.integer(0, H));
      cv::rectangle(img, a, b, pal[r.integer(0, 6)], cv::FILLED);
      cv::rectangle(img, a, b, cv::Scalar(15, 15, 15), 3);
    }
  } else if (style == 1) {  // polygons and circles
    for (int i = 0; i < 18; ++i) {
      std::vector<cv::Point> tri{{r.integer(0, W), r.integer(0, H)}, {r.integer(0, W), r.integer(0, H)},
                                 {r.integer(0, W), r.integer(0, H)}};
      cv::fillConvexPoly(img, tri, pal[r.integer(0, 6)], cv::LINE_AA);
    }
    for (int i = 0; i < 6; ++i)
      cv::circle(img, {r.integer(0, W), r.integer(0, H)}, r.integer(6, W / 5), pal[r.integer(0, 6)], cv::FILLED,
                 cv::LINE_AA);
  } else if (style == 2) {  // checker field with stars
    const int cell = r.integer(16, 40);
    for (int y = 0; y < H; y += cell)
      for (int x = 0; x < W; x += cell)
        if (((x + y) / cell) % 2 == 0) cv::rectangle(img, {x, y}, {x + cell, y + cell}, pal[r.integer(0, 4)], cv::FILLED);
    for (int i = 0; i < 8; ++i) {
      const cv::Point c(r.integer(0, W), r.integer(0, H));
      const int rad = r.integer(8, 30);
      std::vector<cv::Point> star;
      for (int k = 0; k < 10; ++k) {
        const double a = k * 3.14159265 / 5, rr = (k % 2) ? rad * 0.45 : rad;
        star.emplace_back(c.x + static_cast<int>(rr * std::cos(a)), c.y + static_cast<int>(rr * std::sin(a)));
      }
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{star}, pal[r.integer(0, 6)], cv::LINE_AA);
    }
  } else {  // "photo": horizon, sun, buildings
    cv::rectangle(img, {0, H / 2}, {W, H}, pal[1], cv::FILLED);
    cv::circle(img, {r.integer(0, W), r.integer(H / 8, H / 3)}, r.integer(10, 30), cv::Scalar(80, 220, 250), cv::FILLED);
    for (int x = 0; x < W;) {
      const int bw = r.integer(14, 40), bh = r.integer(H / 8, H / 2);
      cv::rectangle(img, {x, H / 2 - bh + H / 4}, {x + bw, H}, pal[r.integer(0, 6)], cv::FILLED);
      for (int wy = H / 2 - bh + H / 4 + 6; wy < H - 8; wy += 12)
        for (int wx = x + 4; wx < x + bw - 6; wx += 9) cv::rectangle(img, {wx, wy}, {wx + 4, wy + 6}, pal[6], cv::FILLED);
      x += bw + r.integer(0, 6);
    }
  }
  // Title and caption glyphs: dense corners, unique per poster.
  const int lines = r.integer(1, 3);
  for (int i = 0; i < lines; ++i) {
    const double scale = r.uniform(0.6, 1.4) * W / 256.0;
    const cv::Point org(r.integer(4, std::max(5, W / 3)), r.integer(H / 6, H - 8));
    const cv::Scalar ink = pal[r.integer(5, 6)];
    cv::putText(img, random_word(r), org, cv::FONT_HERSHEY_DUPLEX, scale, ink == pal[5] ? pal[6] : pal[5], 5, cv::LINE_AA);
    cv::putText(img, random_word(r).substr(0, 6), org, cv::FONT_HERSHEY_DUPLEX, scale, ink, 2, cv::LINE_AA);
  }
  cv::rectangle(img, {0, 0}, {W - 1, H - 1}, cv::Scalar(245, 245, 245), std::max(4, W / 28));
  return texture_from_bgr(img, "poster_" + std::to_string(seed));
}

Texture make_window(std::uint64_t seed, float aspect) {
  Rng r(seed * 104729 + 3);
  const cv::Size sz = sized(aspect, 192);
  const int W = sz.width, H = sz.height;
  cv::Mat img(sz, CV_8UC3);
  // Sky gradient, hills, trees.
  for (int y = 0; y < H; ++y) {
    const double t = static_cast<double>(y) / H;
    cv::line(img, {0, y}, {W, y}, cv::Scalar(250 - 60 * t, 220 - 40 * t, 170 - 30 * t));
  }
  const int horizon = static_cast<int>(H * r.uniform(0.5, 0.75));
  std::vector<cv::Point> hill{{0, H}, {0, horizon}};
  for (int x = 0; x <= W; x += 16) hill.emplace_back(x, horizon + r.integer(-12, 12));
  hill.emplace_back(W, H);
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{hill}, cv::Scalar(60, r.integer(120, 170), 70), cv::LINE_AA);
  for (int i = 0; i < r.integer(2, 6); ++i) {
    const int x = r.integer(0, W), s = r.integer(10, 26);
    cv::rectangle(img, {x - 2, horizon - s / 2}, {x + 2, horizon + s / 2}, cv::Scalar(30, 50, 80), cv::FILLED);
    cv::circle(img, {x, horizon - s / 2}, s / 2, cv::Scalar(40, r.integer(90, 140), 40), cv::FILLED, cv::LINE_AA);
  }
  // Frame and mullions.
  const cv::Scalar frame = r.chance(0.5) ? cv::Scalar(235, 235, 235) : cv::Scalar(40, 70, 110);
  const int th = std::max(5, W / 20);
  cv::rectangle(img, {0, 0}, {W - 1, H - 1}, frame, th * 2);
  const int nx = r.integer(1, 3), ny = r.integer(1, 2);
  for (int i = 1; i < nx; ++i) cv::line(img, {W * i / nx, 0}, {W * i / nx, H}, frame, th);
  for (int j = 1; j < ny; ++j) cv::line(img, {0, H * j / ny}, {W, H * j / ny}, frame, th);
  return texture_from_bgr(img, "window_" + std::to_string(seed));
}

Texture make_rug(std::uint64_t seed, float aspect) {
  Rng r(seed * 15485863 + 11);
  const cv::Size sz = sized(aspect, 256);
  const int W = sz.width, H = sz.height;
  const auto pal = palette(r);
  cv::Mat img(sz, CV_8UC3, pal[0]);
  const int b = std::max(8, std::min(W, H) / 10);
  cv::rectangle(img, {0, 0}, {W - 1, H - 1}, pal[1], b);
  cv::rectangle(img, {b, b}, {W - b - 1, H - b - 1}, pal[5], 3);
  const int cell = r.integer(20, 40);
  for (int y = b + cell / 2; y < H - b; y += cell)
    for (int x = b + cell / 2; x < W - b; x += cell) {
      const int s = cell / 2 - 2;
      std::vector<cv::Point> diamond{{x, y - s}, {x + s, y}, {x, y + s}, {x - s, y}};
      cv::fillConvexPoly(img, diamond, pal[2 + ((x / cell + y / cell) % 3)], cv::LINE_AA);
    }
  return texture_from_bgr(img, "rug_" + std::to_string(seed));
}

Texture make_books(std::uint64_t seed) {
  Rng r(seed * 32452843 + 5);
  cv::Mat img(128, 256, CV_8UC3, cv::Scalar(30, 40, 55));
  for (int x = 0; x < 256;) {
    const int w = r.integer(6, 18), top = r.integer(0, 40);
    const cv::Scalar c = random_colour(r, 30, 230);
    cv::rectangle(img, {x, top}, {x + w - 1, 127}, c, cv::FILLED);
    cv::line(img, {x, top + 20}, {x + w - 1, top + 20}, cv::Scalar(230, 220, 200), 2);
    x += w + r.integer(0, 2);
  }
  return texture_from_bgr(img, "books_" + std::to_string(seed));
}

}  // namespace fn::sim::detail
