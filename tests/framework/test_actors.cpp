// Actors that exist only for the framework's tests (kept out of the shipped binary):
// a failing actor, a privileged source, an agent probe, an actor with a required parameter.
#include <stdexcept>
#include <string>
#include <vector>

#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::test_actors {

/// Throws at a given tick for episodes whose id is in a given residue class:
/// the test subject for failure isolation.
class Faulty : public Actor {
 public:
  Input<fn_Scalar> value{this, "value"};
  Param<int> fail_at{this, "fail_at", 3, "tick at which to throw", Range{0, 1e9}};
  Param<int> every_nth_episode{this, "every_nth_episode", 2, "throw in episodes with id % n == 0", Range{1, 1e9}};
  void fire(FireContext& ctx) override {
    if (int(ctx.tick()) == *fail_at && ctx.episode().id % std::uint64_t(*every_nth_episode) == 0)
      throw std::runtime_error("deliberate failure in episode " + std::to_string(ctx.episode().id));
  }
};

/// Publishes a privileged value (ground truth).
class Oracle : public Actor {
 public:
  Output<fn_Scalar> truth{this, "truth", Privileged{}};
  void fire(FireContext& ctx) override {
    auto m = truth.make();
    m->value = double(ctx.tick());
    truth.write(m);
  }
};

/// An agent-side actor: the validator refuses it privileged inputs.
class AgentProbe : public Actor {
 public:
  Input<fn_Scalar> value{this, "value"};
  Output<fn_Scalar> action{this, "action"};
  bool is_agent() const override { return true; }
  void fire(FireContext& ctx) override {
    auto m = action.make();
    m->value = value.latest() ? value.latest()->value * 2 : 0.0;
    action.write(m);
    ctx.report(name() + ".last", m->value);
  }
};

/// Needs a parameter; for validation tests.
class NeedsModel : public Actor {
 public:
  Param<std::string> model{this, "model", Required{}, "weights file"};
  Param<std::vector<double>> size{this, "size", {96, 128}, "input size"};
  Param<std::string> mode{this, "mode", "fast", "a word parameter", OneOf{{"fast", "exact"}}};
  Output<fn_Scalar> out{this, "out"};
  void configure(Resources&) override {
    if (model->empty()) throw std::runtime_error("model path is empty");
  }
  void fire(FireContext&) override {}
};

}  // namespace fn::test_actors

FEUDALNAV_REGISTER_ACTOR(fn::test_actors::Faulty, "Faulty", "throws at a given tick (failure isolation)");
FEUDALNAV_REGISTER_ACTOR(fn::test_actors::Oracle, "Oracle", "publishes a privileged ground-truth value");
FEUDALNAV_REGISTER_ACTOR(fn::test_actors::AgentProbe, "AgentProbe", "an agent actor (may not read privileged data)");
FEUDALNAV_REGISTER_ACTOR(fn::test_actors::NeedsModel, "NeedsModel", "has a required parameter");
