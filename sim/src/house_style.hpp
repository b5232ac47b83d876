// Internal to sim/: appearances of generated houses other than the default.
#pragma once

#include <cstdint>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

/// Turns every material of `scene` into a flat colour (house_style.cpp);
/// geometry is left as it is. `seed` fixes the colours.
void make_plain(Scene& scene, std::uint64_t seed);

}  // namespace fn::sim::detail
