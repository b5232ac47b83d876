// DepthWaypoint: the learning-free twin of WayNet, so that every learned
// variant has a twin to beat with the same worker and matcher. It points at
// the deepest free column of the depth image: mean depth of each column over
// the middle band of rows (misses count as max_depth), smoothed over a tenth
// of the width; the waypoint is that column at mid height (a "go there" cell
// of the worker's top row). When even the deepest column is nearer than
// `clearance`, it points at the bottom row on the deeper side (a turn). The
// goal override is the same as WayNet's.
#include <algorithm>

#include "agent/goal_override.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/actors/vision/cv_image.hpp"

namespace fn::actors {
namespace {

class DepthWaypoint : public Actor {
 public:
  Param<double> clearance{this, "clearance", 0.75, "metres below which the deepest column means turn", Range{0, 100}};
  Param<double> steer_confidence{this, "steer_confidence", 0,
                                 "also head for goal matches this confident, below beta (0 = only seen goals)",
                                 Range{0, 1}};
  Param<double> max_depth{this, "max_depth", 10.0, "depth a miss counts as, metres", Range{0.1, 1000}};

  Input<fn_Image> depth{this, "depth"};
  Input<fn_GoalMatch> goal{this, "goal", Optional{}};
  Output<fn_Waypoint> waypoint{this, "waypoint"};

  bool is_agent() const override { return true; }

  void fire(FireContext& ctx) override {
    const auto d = depth.latest();
    if (!d) throw std::runtime_error(name() + ": no depth");
    auto w = waypoint.make();
    if (!agent::goal_override(goal.latest().get(), ctx.tick(), *w, *steer_confidence)) {
      const cv::Mat z = vision::depth_view(*d, name() + ".depth");
      std::vector<double> column(std::size_t(z.cols), 0.0);
      const int y0 = z.rows / 3, y1 = 2 * z.rows / 3;
      for (int y = y0; y < y1; ++y) {
        const float* row = z.ptr<float>(y);
        for (int x = 0; x < z.cols; ++x) column[std::size_t(x)] += row[x] > 0 ? std::min<double>(row[x], *max_depth) : *max_depth;
      }
      for (auto& c : column) c /= double(std::max(1, y1 - y0));
      const int half = std::max(1, z.cols / 20);
      int best = z.cols / 2;
      double best_depth = -1;
      double left_sum = 0, right_sum = 0;
      for (int x = 0; x < z.cols; ++x) {
        double s = 0;
        int n = 0;
        for (int k = std::max(0, x - half); k <= std::min(z.cols - 1, x + half); ++k) s += column[std::size_t(k)], ++n;
        s /= n;
        // Ties go to the column nearest the centre: straight ahead when all is open.
        if (s > best_depth + 1e-9 || (std::abs(s - best_depth) <= 1e-9 && std::abs(x - z.cols / 2) < std::abs(best - z.cols / 2)))
          best_depth = s, best = x;
        (x < z.cols / 2 ? left_sum : right_sum) += column[std::size_t(x)];
      }
      if (best_depth >= *clearance) {
        w->x = float(best) + 0.5f;
        w->y = 0.5f * float(z.rows);
      } else {
        w->x = (left_sum >= right_sum ? 0.2f : 0.8f) * float(z.cols);
        w->y = 0.9f * float(z.rows);
      }
      w->source = 0;
    }
    waypoint.write(w);
  }
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::DepthWaypoint, "DepthWaypoint",
                         "agent (mid level, learning-free): waypoint at the deepest free column, goal override");
