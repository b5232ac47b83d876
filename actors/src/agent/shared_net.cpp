#include "agent/shared_net.hpp"

#include <stdexcept>

#include "feudalnav/framework/core_gate.hpp"

namespace fn::agent {

namespace {
/// One pipeline's sample in a batch, and where its outputs go.
struct Request {
  const float* input;
  float* output;
};
}  // namespace

struct SharedNet::State {
  std::shared_ptr<const nets::Net> net;
};

SharedNet::SharedNet(Resources& resources, const std::string& path, const std::string& kind, bool batched) {
  state_ = resources.get<State>("net:" + path, [&] {
    auto s = std::make_shared<State>();
    s->net = nets::Net::load(path);
    return std::shared_ptr<const State>(s);
  });
  if (state_->net->spec().kind != kind)
    throw std::runtime_error("model file " + path + " holds a " + state_->net->spec().kind + ", not a " + kind);
  if (batched && resources.core_gate()) {
    std::shared_ptr<const nets::Net> net = state_->net;
    queue_ = &resources.core_gate()->queue("net:" + path, [net](const std::vector<void*>& requests) {
      const nets::NetSpec& s = net->spec();
      const std::size_t in = std::size_t(s.input_channels()) * std::size_t(s.input_height) * std::size_t(s.input_width);
      const std::size_t out = std::size_t(s.outputs);
      std::vector<float> inputs(in * requests.size()), outputs(out * requests.size());
      for (std::size_t i = 0; i < requests.size(); ++i) {
        const auto* r = static_cast<const Request*>(requests[i]);
        std::copy(r->input, r->input + in, inputs.begin() + long(i * in));
      }
      net->forward(inputs.data(), int(requests.size()), outputs.data());
      for (std::size_t i = 0; i < requests.size(); ++i)
        std::copy(outputs.begin() + long(i * out), outputs.begin() + long((i + 1) * out), static_cast<Request*>(requests[i])->output);
    });
  }
}

SharedNet::~SharedNet() = default;

const nets::NetSpec& SharedNet::spec() const { return state_->net->spec(); }
const nets::Net& SharedNet::net() const { return *state_->net; }

std::vector<float> SharedNet::run(const std::vector<float>& input) const {
  const nets::NetSpec& s = spec();
  const std::size_t expected = std::size_t(s.input_channels()) * std::size_t(s.input_height) * std::size_t(s.input_width);
  if (input.size() != expected)
    throw std::logic_error("network input of " + std::to_string(input.size()) + " floats, expected " + std::to_string(expected));
  std::vector<float> out(std::size_t(s.outputs));
  if (queue_) {
    Request r{input.data(), out.data()};
    queue_->submit(&r);
  } else {
    state_->net->forward(input.data(), 1, out.data());
  }
  return out;
}

}  // namespace fn::agent
