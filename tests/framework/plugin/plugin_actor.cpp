// An actor library loaded at run time from a graph's `plugins:` list.
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace {
class PluginTripler : public fn::Actor {
 public:
  fn::Output<fn_Scalar> out{this, "out"};
  void fire(fn::FireContext& ctx) override {
    auto m = out.make();
    m->value = 3.0 * ctx.tick();
    out.write(m);
    ctx.report("tripled", m->value);
  }
};
}  // namespace

FEUDALNAV_REGISTER_ACTOR(PluginTripler, "PluginTripler", "a plugin actor (tests)");
