// DAgger's learner: a WayNet clicking on a demonstration's observations
// outside the actor graph, so that the network being trained can drive the
// rollout while the demonstrator labels every state it visits. It builds its
// inputs as the agent does (agent/net_input.hpp): for the map variants the
// high-level manager's encoder and memory proxy map over every frame of the
// trajectory, drawn at WayNet's input size; for the stacked variants the
// current frame and the two before it. That is also how `train waynet`
// rebuilds them from the recorded frames.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/nets/net.hpp"

namespace fn::learning {

class WayNetLearner {
 public:
  /// `waynet` (kind waynet, any variant); `encoder` and `alpha` are needed
  /// for the map variants only (null / ignored otherwise). The nets are
  /// shared: several learners may run on one pair from several threads.
  WayNetLearner(std::shared_ptr<const nets::Net> waynet, std::shared_ptr<const nets::Net> encoder, double alpha);

  /// Forgets the trajectory so far: its map and its frame stack.
  void reset();

  /// The pixel WayNet clicks on one observation: `rgb` w x h x 3 bytes,
  /// `depth` w x h metres. Every frame of a trajectory goes through here in
  /// order (the map and the stack grow with each).
  std::pair<float, float> click(const std::uint8_t* rgb, const float* depth, int w, int h);

 private:
  std::shared_ptr<const nets::Net> waynet_, encoder_;
  agent::MemoryProxyMap map_;
  int frame_channels_, frames_;
  std::deque<std::vector<float>> history_;
};

}  // namespace fn::learning
