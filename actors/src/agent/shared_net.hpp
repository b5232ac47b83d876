// A network as an actor uses it: loaded once per executor through
// fn::Resources (every pipeline shares the weights), run one sample at a time
// from the actor's point of view. When the executor gates its pipelines
// (fn::CoreGate), samples of concurrent pipelines are run as one batch.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/resources.hpp"
#include "feudalnav/nets/net.hpp"

namespace fn {
class BatchQueue;
}

namespace fn::agent {

class SharedNet {
 public:
  /// Loads `path` (once per executor) and checks it is a network of `kind`;
  /// `batched` joins concurrent pipelines' samples into one forward pass.
  SharedNet(Resources& resources, const std::string& path, const std::string& kind, bool batched);
  ~SharedNet();
  const nets::NetSpec& spec() const;
  /// The network itself (for a bc net's step(), which batching does not cover).
  const nets::Net& net() const;
  /// One sample in (spec().input_channels() x H x W floats), its outputs out.
  std::vector<float> run(const std::vector<float>& input) const;

 private:
  struct State;
  std::shared_ptr<const State> state_;
  BatchQueue* queue_ = nullptr;  ///< set when batching across pipelines
};

}  // namespace fn::agent
