// WayNet's frame sets as the agent sees them: the demonstrations' frames at the
// network's input size plus, for the map variants, the memory proxy map the
// high-level manager builds along each trajectory. Shared by `train waynet`
// and `eval-waynet`, so that a model is scored on the inputs it was trained on.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/nets/net.hpp"
#include "feudalnav/learning/dataset.hpp"

namespace fn::learning {

/// The alpha that `eval-encoders` calibrated for an encoder (ENCODER.json's "alpha"), or -1.
double calibrated_alpha(const std::string& encoder_file);

/// Loads `dirs`' frames at width x height (a progress bar on stderr) and, when
/// `variant` has a map, draws each frame's memory proxy map with `encoder` and `alpha`.
FrameSet load_waynet_frames(const std::vector<std::string>& dirs, int width, int height,
                                      const std::string& variant, const nets::Net* encoder, double alpha);

}  // namespace fn::learning
