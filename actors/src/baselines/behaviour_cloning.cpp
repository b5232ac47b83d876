// BehaviourCloning: the paper's behaviour-cloning baseline. A ResNet-18 + GRU
// (a model file of kind bc, `feudalnav train bc`) makes the demonstrator's
// choice at each observation: one worker-grid cell's actions (turn then
// forward, forward, or a turn), taken over the next ticks; the GRU state runs
// through the episode. It stops by the same rule as the worker (stop_rule.hpp)
// on the goal matcher's output, and is otherwise blind to the goal, as a flat
// policy trained on goal-free demonstrations is. An agent actor: RGB-D and the
// matcher's output only.
#include <random>

#include "feudalnav/actors/agent/net_input.hpp"
#include "agent/shared_net.hpp"
#include "agent/stop_rule.hpp"
#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::actors {
namespace {

class BehaviourCloning : public Actor {
 public:
  Param<std::string> model{this, "model", Required{}, "behaviour-cloning model file (kind bc)"};
  Param<std::string> policy{this, "policy", "sample", "sample: draw the choice from its scores (seeded); argmax: the best",
                             OneOf{{"sample", "argmax"}}};
  Param<std::string> stop_rule{this, "stop_rule", "position", "depth (the paper's) or position (the located goal)",
                                OneOf{{"depth", "position"}}};
  Param<double> stop_distance{this, "stop_distance", 1.0, "stop_rule depth: metres at the matched centre", Range{0, 100}};
  Param<double> stop_radius{this, "stop_radius", 0.5, "stop_rule position: metres from the located goal", Range{0, 100}};

  Input<fn_Image> rgb{this, "rgb"};
  Input<fn_Image> depth{this, "depth", Optional{}};
  Input<fn_GoalMatch> goal{this, "goal", Optional{}};
  Output<fn_Action> action{this, "action"};

  bool is_agent() const override { return true; }

  void configure(Resources& resources) override {
    net_ = std::make_unique<agent::SharedNet>(resources, *model, "bc", false);
    stop_ = agent::StopRule{*stop_rule, *stop_distance, *stop_radius};
    if (net_->spec().outputs != agent::kGridChoices)
      throw std::runtime_error(*model + ": a bc model scores " + std::to_string(agent::kGridChoices) + " choices, this one " +
                               std::to_string(net_->spec().outputs));
  }
  void reset(const EpisodeInfo&) override {
    hidden_.assign(std::size_t(net_->spec().hidden), 0.0f);
    plan_.clear();
  }

  void fire(FireContext& ctx) override {
    const auto obs = rgb.latest();
    if (!obs) throw std::runtime_error(name() + ": no observation");
    const double draw = std::uniform_real_distribution<double>(0.0, 1.0)(ctx.rng());  // every tick: a fixed stream
    const auto g = goal.latest();
    if (g && g->stamp.tick == ctx.tick() && stop_.stops(*g)) return emit(agent::kStop);
    if (plan_.empty()) plan_ = agent::choice_actions(choose(*obs, draw));  // 0..4: never empty
    const std::uint8_t a = plan_.front();
    plan_.erase(plan_.begin());
    emit(a);
  }

 private:
  int choose(const fn_Image& obs, double draw) {
    const nets::NetSpec& s = net_->spec();
    const int channels = nets::variant_frame_channels(s.variant);
    const auto d = depth.latest();
    if (channels > 3 && !d) throw std::runtime_error(name() + ": the " + s.variant + " model needs the depth input");
    std::vector<float> input;
    agent::append_frame(obs, d.get(), nullptr, channels, s.input_width, s.input_height, input);
    std::vector<float> scores(std::size_t(s.outputs));
    net_->net().step(input.data(), hidden_.data(), scores.data());
    if (*policy == "argmax") return int(std::max_element(scores.begin(), scores.end()) - scores.begin());
    // Softmax, then the choice whose cumulative probability passes the tick's draw.
    const float top = *std::max_element(scores.begin(), scores.end());
    double total = 0;
    for (auto& v : scores) total += (v = std::exp(v - top));
    double acc = 0;
    for (std::size_t k = 0; k < scores.size(); ++k)
      if ((acc += scores[k] / total) >= draw) return int(k);
    return int(scores.size()) - 1;
  }
  void emit(std::uint8_t code) {
    auto a = action.make();
    a->code = code;
    action.write(a);
  }

  std::unique_ptr<agent::SharedNet> net_;
  agent::StopRule stop_;
  std::vector<float> hidden_;
  std::vector<std::uint8_t> plan_;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::BehaviourCloning, "BehaviourCloning",
                         "agent (baseline): ResNet-18 + GRU behaviour cloning of the demonstrations, the worker's stop rule");
