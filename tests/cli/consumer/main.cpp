// A user's own actor library, registered without editing the framework.
#include <feudalnav/framework/executor.hpp>
#include <feudalnav/framework/messages.hpp>
#include <feudalnav/framework/registry.hpp>
#include <iostream>
class Doubler : public fn::Actor {
 public:
  fn::Output<fn_Scalar> out{this, "out"};
  void fire(fn::FireContext& ctx) override { auto m = out.make(); m->value = 2.0 * ctx.tick(); out.write(m); ctx.report("last", m->value); }
};
FEUDALNAV_REGISTER_ACTOR(Doubler, "Doubler", "doubles the tick");
int main() {
  auto g = fn::parse_graph("name: c\nmax_ticks: 5\nactors:\n  d: {type: Doubler}\n", "c.yaml");
  fn::Executor ex(g, {});
  for (const auto& r : ex.run(fn::make_episodes(2, 1))) std::cout << r.to_json() << "\n";
}
