// The executor's pool owns the cores: OpenCV (keypoint matching, image work
// inside actors) gets only the threads the executor leaves per firing.
#include <opencv2/core/utility.hpp>

#include "feudalnav/framework/executor.hpp"

namespace {
const bool registered = [] {
  fn::add_thread_budget_hook([](int threads_per_firing) { cv::setNumThreads(threads_per_firing); });
  return true;
}();
}  // namespace
