// Internal to sim/: surface colour of a material at a texture coordinate.
// Inline because the renderer calls it once per pixel; everything here must
// stay cheap next to a ray cast (the renderer's throughput goal is >= 0.9x raw
// Embree), so noise is hashed value noise and patterns are closed-form.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

inline float hash01(int x, int y, std::uint32_t seed = 0) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u +
                    seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return static_cast<float>(h & 0xFFFFFFu) * (1.0f / 16777215.0f);
}

/// Smooth value noise in [0, 1].
inline float value_noise(float x, float y, std::uint32_t seed = 0) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  float tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0f - 2.0f * tx);
  ty = ty * ty * (3.0f - 2.0f * ty);
  const float a = hash01(ix, iy, seed), b = hash01(ix + 1, iy, seed);
  const float c = hash01(ix, iy + 1, seed), d = hash01(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

inline float fract(float x) { return x - std::floor(x); }

/// A texture resampled to power-of-two sides with a box-filtered mip chain,
/// RGB8. Sampling is nearest-texel at the mip level matching the pixel's
/// footprint: power-of-two sides make wrapping a bit mask, and the whole
/// lookup stays a few instructions (the renderer's budget is a few ns/pixel).
struct Tex8 {
  struct Level {
    int w = 1, h = 1;
    std::vector<std::uint8_t> rgb;
  };
  std::vector<Level> levels;
  float size0 = 1.0f;  ///< max(w, h) of level 0

  /// Takes level 0 (already power-of-two, w*h*3 bytes) and builds the chain.
  Tex8(int w, int h, std::vector<std::uint8_t> rgb0) {
    levels.push_back({w, h, std::move(rgb0)});
    size0 = static_cast<float>(std::max(w, h));
    while (levels.back().w > 1 || levels.back().h > 1) {
      const Level& p = levels.back();
      Level n{std::max(1, p.w / 2), std::max(1, p.h / 2), {}};
      n.rgb.resize(static_cast<std::size_t>(n.w) * n.h * 3);
      for (int y = 0; y < n.h; ++y)
        for (int x = 0; x < n.w; ++x)
          for (int c = 0; c < 3; ++c) {
            int s = 0;
            for (int dy = 0; dy < 2; ++dy)
              for (int dx = 0; dx < 2; ++dx)
                s += p.rgb[(static_cast<std::size_t>(std::min(2 * y + dy, p.h - 1)) * p.w + std::min(2 * x + dx, p.w - 1)) * 3 + c];
            n.rgb[(static_cast<std::size_t>(y) * n.w + x) * 3 + c] = static_cast<std::uint8_t>((s + 2) / 4);
          }
      levels.push_back(std::move(n));
    }
    // One byte of padding per level: the renderer's SIMD path reads each 3-byte texel as 4 bytes.
    for (Level& l : levels) l.rgb.push_back(0);
  }

  /// Mip level index for a pixel footprint (in UV units), from the float's exponent bits.
  int level_index(float footprint) const {
    const float texels = footprint * size0;
    int li = 0;
    // floor(log2(texels)): a pixel covers 1-2 texels. (The coarser ceil level
    // measured no faster here and cost keypoint matches: 53 vs 58 median inliers.)
    if (texels > 1.0f) {
      std::uint32_t bits;
      std::memcpy(&bits, &texels, 4);
      li = std::min(static_cast<int>((bits >> 23) & 255u) - 127, static_cast<int>(levels.size()) - 1);
    }
    return li;
  }
  /// Mip level for a pixel footprint (in UV units).
  const Level& level(float footprint) const { return levels[level_index(footprint)]; }
  /// Nearest texel of level `li` at level-0 texel coordinates (U, V) = (u * w0, v * h0).
  /// Level li's texel is level 0's shifted right by li: floor(U / 2^li) == floor(U) >> li,
  /// so this reads the same texel as fetch(levels[li], u, v) (sides are powers of two).
  const std::uint8_t* fetch_scaled(int li, float U, float V) const {
    const Level& l = levels[li];
    int x = static_cast<int>(U), y = static_cast<int>(V);
    x -= U < static_cast<float>(x);  // floor for negatives
    y -= V < static_cast<float>(y);
    return &l.rgb[(static_cast<std::size_t>((y >> li) & (l.h - 1)) * l.w + ((x >> li) & (l.w - 1))) * 3];
  }
  /// Nearest texel of a level, wrapping; (0, 0) is the image's top-left corner (glTF convention).
  static const std::uint8_t* fetch(const Level& l, float u, float v) {
    const float fu = u * l.w, fv = v * l.h;
    int x = static_cast<int>(fu), y = static_cast<int>(fv);
    x -= fu < static_cast<float>(x);  // floor for negatives
    y -= fv < static_cast<float>(y);
    return &l.rgb[(static_cast<std::size_t>(y & (l.h - 1)) * l.w + (x & (l.w - 1))) * 3];
  }
  /// level + fetch; `footprint` is the pixel's size in UV units.
  const std::uint8_t* sample(float u, float v, float footprint) const { return fetch(level(footprint), u, v); }
};

/// Procedural pattern colour at (u, v) in pattern cells. `footprint` is the
/// pixel's size in cells: patterns fade to their mean colour as cells shrink
/// below a pixel, which keeps small renders from aliasing into noise.
inline Eigen::Vector3f pattern_colour(const Material& m, float u, float v, float footprint) {
  const Eigen::Vector3f& a = m.albedo;
  const Eigen::Vector3f& b = m.secondary;
  float mix = 0.0f;   // 0 = albedo, 1 = secondary
  float mean = 0.5f;  // the pattern's average mix, for the far fade
  float shade = 1.0f; // per-cell brightness variation
  switch (m.pattern) {
    case Material::Pattern::Solid:
      return a;
    case Material::Pattern::Checker:
      mix = ((static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) & 1) ? 1.0f : 0.0f;
      break;
    case Material::Pattern::Stripes:
      mix = fract(u) < 0.5f ? 0.0f : 1.0f;
      break;
    case Material::Pattern::Noise: {
      const float n = 0.65f * value_noise(u, v) + 0.35f * value_noise(2.7f * u + 5.1f, 2.7f * v + 1.3f, 7);
      mix = std::clamp((n - 0.25f) * 2.0f, 0.0f, 1.0f);
      break;
    }
    case Material::Pattern::Wood: {
      // Planks one cell wide along u, staggered in v; grain rings inside each plank.
      const float pu = std::floor(u);
      const int plank = static_cast<int>(pu);
      const float pv = v + hash01(plank, 3) * 7.0f;
      const int board = static_cast<int>(std::floor(pv * 0.5f));
      const float grain = fract(4.0f * (pv * 0.15f + 0.6f * value_noise(u * 6.0f, pv * 0.7f, 11)));
      mix = 0.25f + 0.5f * grain;
      shade = 0.85f + 0.3f * hash01(plank, board, 5);
      const float eu = fract(u), ev = fract(pv * 0.5f);
      if (eu < 0.03f || eu > 0.97f || ev < 0.01f) {
        mix = 1.0f;
        shade = 0.6f;
      }
      mean = 0.55f;
      break;
    }
    case Material::Pattern::Tiles: {
      const float fu = fract(u), fv = fract(v);
      const int tu = static_cast<int>(std::floor(u)), tv = static_cast<int>(std::floor(v));
      const bool grout = fu < 0.05f || fv < 0.05f;
      mix = grout ? 1.0f : 0.0f;
      shade = grout ? 1.0f : 0.86f + 0.28f * hash01(tu, tv, 9);
      mean = 0.1f;
      break;
    }
  }
  Eigen::Vector3f c = (a + (b - a) * mix) * shade;
  if (footprint > 0.3f) {
    const float f = std::min(1.0f, (footprint - 0.3f) * 2.0f);
    const Eigen::Vector3f avg = a + (b - a) * mean;
    c = c + (avg - c) * f;
  }
  return c;
}

}  // namespace fn::sim::detail
