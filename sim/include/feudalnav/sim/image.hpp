// An RGB8 image in memory and as a PNG file: what the renderer's frames, the
// top-down maps and the videos are handed around and written as.
#pragma once

#include <string>
#include <vector>

namespace fn::sim {

/// An RGB8 image, row-major, `width * height * 3` bytes.
struct Image8 {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

/// Writes an Image8 as PNG; throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const Image8& image);

}  // namespace fn::sim
