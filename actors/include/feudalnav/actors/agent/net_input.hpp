// The input planes of a network (WayNet or encoder) from one observation:
// RGB / 255, depth / max_depth clipped to [0, 1], and the memory proxy map's
// RGB / 255, each resized to the network's input size, channel-major.
#pragma once

#include <vector>

#include "feudalnav/framework/messages.hpp"

namespace fn::agent {

/// Metres that depth 1.0 stands for (the simulator's range).
constexpr float kDepthScale = 10.0f;

/// Appends `frame_channels` planes (3: rgb; 4: + depth; 7: + map) of
/// width x height floats to `out`. `depth` / `map` may be null when unused.
void append_frame(const fn_Image& rgb, const fn_Image* depth, const fn_Image* map, int frame_channels, int width,
                  int height, std::vector<float>& out);

/// The same from raw buffers (the training data's path, so that it matches the
/// agent's exactly): `rgb` w x h x 3, `depth` w x h metres, `map` map_w x map_h x 3.
void append_frame(const std::uint8_t* rgb, const float* depth, int w, int h, const std::uint8_t* map, int map_w,
                  int map_h, int frame_channels, int width, int height, std::vector<float>& out);

}  // namespace fn::agent
