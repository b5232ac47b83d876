// Demonstrations as training samples: every frame of a set of LAVN
// trajectories at one network input size, held compactly (RGB and map as
// bytes, depth as 16-bit), with what each sample is labelled with. The
// planes are made by the agent's own input code (agent/net_input.hpp) from
// the full-size images, so a network sees in training exactly what it sees
// in an episode. Decoding 640 x 480 JPEG + PNG is the slow part: each
// trajectory's planes are cached beside it (frames_<W>x<H>.bin).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "feudalnav/learning/lavn.hpp"

namespace fn::learning {

struct FrameSet {
  int width = 0, height = 0;            ///< the network input size
  int image_width = 0, image_height = 0;///< the observations' size (for click fractions)
  std::vector<std::uint8_t> rgb;        ///< per frame 3 planes of width x height
  std::vector<std::uint16_t> depth;     ///< per frame 1 plane: clipped depth / 10 m, times 65535
  std::vector<std::uint8_t> map;        ///< per frame 3 planes (empty until maps are built)
  std::vector<float> click;             ///< per frame (x / image_width, y / image_height)
  std::vector<Eigen::Vector3f> position;///< ground truth, for evaluation and statistics only
  std::vector<float> yaw;
  std::vector<int> trajectory;          ///< per frame: index into `trajectories`
  std::vector<int> first;               ///< per trajectory: its first frame's index
  std::vector<LavnTrajectory> trajectories;

  std::size_t size() const { return trajectory.size(); }
  std::size_t plane() const { return std::size_t(width) * std::size_t(height); }
  /// Index of the frame `back` steps before `frame` in its trajectory (clamped to its first).
  int earlier(int frame, int back) const;
  /// Appends frame `frame`'s planes as floats: 3 (rgb), 4 (+ depth) or 7 (+ map).
  void append(int frame, int frame_channels, float* out) const;
};

/// Reads every frame of `dirs` at width x height, `threads` trajectories at a
/// time; `progress(done, total)` in frames. Throws naming a bad file.
FrameSet load_frame_set(const std::vector<std::string>& dirs, int width, int height, int threads,
                        const std::function<void(long, long)>& progress = {});

/// Fills a network's batch from a frame set: `variant` (net.hpp's names) says
/// which planes and how many consecutive frames (oldest first, as the agent
/// stacks them).
void fill_variant(const FrameSet& set, const std::string& variant, const std::vector<int>& rows, float* out);

}  // namespace fn::learning
