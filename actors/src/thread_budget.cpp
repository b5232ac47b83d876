// The executor's pool owns the cores: OpenCV (keypoint matching, image work
// inside actors) gets only the threads the executor leaves per firing, and
// libtorch always one. One intra-op thread keeps a network's numbers the same
// whatever the thread count (determinism) and, on 2 loaded cores, is faster
// than two spinning threads fighting the other pipelines (docs/AGENT.md).
#include <opencv2/core/utility.hpp>

#include "feudalnav/framework/executor.hpp"
#include "feudalnav/nets/net.hpp"

namespace {
const bool registered = [] {
  fn::add_thread_budget_hook([](int threads_per_firing) {
    cv::setNumThreads(threads_per_firing);
    fn::nets::set_torch_threads(1);
  });
  return true;
}();
}  // namespace
