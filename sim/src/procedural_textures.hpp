// Internal to sim/: image textures drawn procedurally for generated houses.
// Posters and pictures are busy on purpose (many shapes, glyphs and hard
// edges) so that ORB-style keypoints find and re-find them from nearby views.
#pragma once

#include <cstdint>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

/// A unique poster/picture; `seed` fixes its content. Aspect is width/height.
Texture make_poster(std::uint64_t seed, float aspect);
/// A window: frame, mullions and an outdoor view (sky, hills, trees).
Texture make_window(std::uint64_t seed, float aspect);
/// A rug with borders and a geometric field.
Texture make_rug(std::uint64_t seed, float aspect);
/// Book spines for a shelf row.
Texture make_books(std::uint64_t seed);

}  // namespace fn::sim::detail
