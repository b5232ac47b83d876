// RandomAgent: a seeded uniform choice of move_forward / turn_left /
// turn_right each tick, and stop with probability stop_probability: the floor
// every agent must clear.
#include <random>

#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::actors {
namespace {

class RandomAgent : public Actor {
 public:
  Param<double> stop_probability{this, "stop_probability", 0.01, "chance of stop each tick", Range{0, 1}};
  Input<fn_Image> rgb{this, "rgb", Optional{}};  // unused: wired so the graph shows what it could see
  Output<fn_Action> action{this, "action"};
  bool is_agent() const override { return true; }
  void fire(FireContext& ctx) override {
    auto a = action.make();
    const bool stop = std::bernoulli_distribution(*stop_probability)(ctx.rng());
    // One of forward, left, right, alike (the codes are consecutive).
    const int move = std::uniform_int_distribution<int>(agent::kForward, agent::kTurnRight)(ctx.rng());
    a->code = stop ? std::uint8_t(agent::kStop) : std::uint8_t(move);
    action.write(a);
  }
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::RandomAgent, "RandomAgent", "agent baseline: uniformly random moves, rare stop");
