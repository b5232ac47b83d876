// Writing observations to image files: RGB PNG, depth as 16-bit millimetre
// PNG (the common RGB-D dataset encoding) or as a colourised preview.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/image.hpp"

namespace fn::sim {

/// The frame's colour as an Image8 (for write_png).
Image8 frame_rgb(const RgbdFrame& frame);
/// Depth mapped through a perceptual colour map, near = bright; 0 (no reading) is black.
Image8 colorize_depth(const RgbdFrame& frame, float max_depth);
/// Depth as a 16-bit single-channel PNG in millimetres (0 = no reading).
/// Throws std::runtime_error naming the file on failure.
void write_depth_png16(const std::string& path, const RgbdFrame& frame);
/// Reads a PNG/JPEG as RGB8; throws std::runtime_error naming the file if it cannot.
Image8 read_image(const std::string& path);

}  // namespace fn::sim
