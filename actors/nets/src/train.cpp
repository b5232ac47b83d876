#include "feudalnav/nets/train.hpp"

#include <random>
#include <stdexcept>

#include "resnet.hpp"

namespace fn::nets {

namespace {
std::size_t sample_size(const NetSpec& s) {
  return std::size_t(s.input_channels()) * std::size_t(s.input_height) * std::size_t(s.input_width);
}

torch::Tensor gather(const std::vector<float>& inputs, const std::vector<int>& rows, const NetSpec& s) {
  const std::size_t n = sample_size(s);
  torch::Tensor t = torch::empty({long(rows.size()), s.input_channels(), s.input_height, s.input_width});
  float* dst = t.data_ptr<float>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    std::copy(inputs.begin() + long(std::size_t(rows[i]) * n), inputs.begin() + long((std::size_t(rows[i]) + 1) * n), dst + i * n);
  return t;
}

/// Runs the optimisation loop shared by both trainers; `loss_of` gives a batch's loss.
double optimise(Net& net, int count, const TrainOptions& o, const std::function<torch::Tensor(const std::vector<int>&)>& loss_of) {
  if (count < 2) throw std::invalid_argument("training needs at least 2 samples");
  torch::manual_seed(o.seed);
  auto& model = net.impl().model;
  model->train();
  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(o.learning_rate));
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<int> pick(0, count - 1);
  double window = 0, last = 0;
  int in_window = 0;
  for (int step = 1; step <= o.steps; ++step) {
    std::vector<int> rows(std::size_t(std::max(2, o.batch)));
    for (auto& r : rows) r = pick(rng);
    adam.zero_grad();
    torch::Tensor loss = loss_of(rows);
    loss.backward();
    adam.step();
    window += loss.item<double>();
    ++in_window;
    if (step % std::max(1, o.report_every) == 0 || step == o.steps) {
      last = window / in_window;
      if (o.progress) o.progress(step, last);
      window = 0;
      in_window = 0;
    }
  }
  model->eval();
  return last;
}
}  // namespace

double train_waynet(Net& net, const std::vector<float>& inputs, const std::vector<float>& targets, const TrainOptions& o) {
  const NetSpec& s = net.spec();
  if (s.kind != "waynet") throw std::invalid_argument("train_waynet needs a waynet, got a " + s.kind);
  const std::size_t n = sample_size(s);
  if (inputs.size() % n != 0 || targets.size() != 2 * (inputs.size() / n))
    throw std::invalid_argument("train_waynet: " + std::to_string(inputs.size()) + " input floats and " +
                                std::to_string(targets.size()) + " targets do not describe whole samples");
  return optimise(net, int(inputs.size() / n), o, [&](const std::vector<int>& rows) {
    torch::Tensor y = torch::empty({long(rows.size()), 2});
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (int k = 0; k < 2; ++k) y[long(i)][k] = targets[std::size_t(rows[i]) * 2 + std::size_t(k)];
    return torch::mse_loss(net.impl().outputs(gather(inputs, rows, s), s), y);
  });
}

double train_encoder(Net& net, const std::vector<float>& inputs, const std::vector<int>& positive, const TrainOptions& o,
                     double temperature) {
  const NetSpec& s = net.spec();
  if (s.kind != "encoder") throw std::invalid_argument("train_encoder needs an encoder, got a " + s.kind);
  const std::size_t n = sample_size(s);
  if (inputs.size() % n != 0 || positive.size() != inputs.size() / n)
    throw std::invalid_argument("train_encoder: one positive index per sample expected");
  for (int p : positive)
    if (p < 0 || std::size_t(p) >= positive.size()) throw std::invalid_argument("train_encoder: positive index out of range");
  return optimise(net, int(positive.size()), o, [&](const std::vector<int>& rows) {
    std::vector<int> pos(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) pos[i] = positive[std::size_t(rows[i])];
    const torch::Tensor a = torch::nn::functional::normalize(net.impl().outputs(gather(inputs, rows, s), s),
                                                             torch::nn::functional::NormalizeFuncOptions().dim(1));
    const torch::Tensor b = torch::nn::functional::normalize(net.impl().outputs(gather(inputs, pos, s), s),
                                                             torch::nn::functional::NormalizeFuncOptions().dim(1));
    const torch::Tensor logits = torch::matmul(a, b.t()) / temperature;
    return torch::nn::functional::cross_entropy(logits, torch::arange(long(rows.size())));
  });
}

}  // namespace fn::nets
