#include "agent/shared_net.hpp"

#include <stdexcept>

namespace fn::agent {

struct SharedNet::State {
  std::shared_ptr<const nets::Net> net;
};

SharedNet::SharedNet(Resources& resources, const std::string& path, const std::string& kind, bool /*batched*/) {
  state_ = resources.get<State>("net:" + path, [&] {
    auto s = std::make_shared<State>();
    s->net = nets::Net::load(path);
    return std::shared_ptr<const State>(s);
  });
  if (state_->net->spec().kind != kind)
    throw std::runtime_error("model file " + path + " holds a " + state_->net->spec().kind + ", not a " + kind);
}

SharedNet::~SharedNet() = default;

const nets::NetSpec& SharedNet::spec() const { return state_->net->spec(); }

std::vector<float> SharedNet::run(const std::vector<float>& input) const {
  const nets::NetSpec& s = spec();
  const std::size_t expected = std::size_t(s.input_channels()) * std::size_t(s.input_height) * std::size_t(s.input_width);
  if (input.size() != expected)
    throw std::logic_error("network input of " + std::to_string(input.size()) + " floats, expected " + std::to_string(expected));
  std::vector<float> out(std::size_t(s.outputs));
  state_->net->forward(input.data(), 1, out.data());
  return out;
}

}  // namespace fn::agent
