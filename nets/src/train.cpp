#include "feudalnav/nets/train.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "resnet.hpp"
#include "weight_file.hpp"

namespace fn::nets {

namespace {
namespace F = torch::nn::functional;

std::size_t sample_size(const NetSpec& s) {
  return std::size_t(s.input_channels()) * std::size_t(s.input_height) * std::size_t(s.input_width);
}

torch::Tensor batch_of(const BatchFill& fill, const std::vector<int>& rows, const NetSpec& s) {
  torch::Tensor t = torch::empty({long(rows.size()), s.input_channels(), s.input_height, s.input_width});
  fill(rows, t.data_ptr<float>());
  return t;
}

torch::Tensor unit(const torch::Tensor& x) { return F::normalize(x, F::NormalizeFuncOptions().dim(1)); }

/// What a trainer keeps besides the net and the optimiser (momentum encoder,
/// groups, queue): tensors and numbers added to, and read back from, its checkpoint.
struct Extra {
  std::function<void(nlohmann::json& meta, NamedTensors& tensors)> save;
  std::function<void(const WeightFile& file, std::vector<std::string>& used)> load;
};

/// A tensor of a checkpoint, or std::runtime_error naming it.
const torch::Tensor& checkpoint_tensor(const WeightFile& file, const std::string& name, std::vector<std::string>& used) {
  const auto it = file.tensors.find(name);
  if (it == file.tensors.end()) throw std::runtime_error("it has no tensor '" + name + "'");
  used.push_back(name);
  return it->second;
}

/// A whole number of a checkpoint's meta, or std::runtime_error naming it.
std::int64_t checkpoint_number(const WeightFile& file, const char* key) {
  if (!file.meta.contains(key) || !file.meta[key].is_number_integer())
    throw std::runtime_error(std::string("its meta has no whole number '") + key + "'");
  return file.meta[key].get<std::int64_t>();
}

/// Copies `from` into `to` when their shapes and types agree (a checkpoint's state tensors).
void restore(torch::Tensor& to, const torch::Tensor& from, const std::string& name) {
  if (from.sizes() != to.sizes() || from.scalar_type() != to.scalar_type())
    throw std::runtime_error("tensor '" + name + "' has another shape or type than this training's");
  torch::NoGradGuard no_grad;
  to.copy_(from);
}

// The checkpoint: the net's weights ("model/..."), Adam's moments per
// parameter ("adam/I/exp_avg", "adam/I/exp_avg_sq"; steps in meta), the step
// and the trainer's extra state, in the weight-file format (no code in it).
void write_checkpoint(const std::string& path, Net& net, torch::optim::Adam& adam, int step, const Extra& extra) {
  nlohmann::json meta = {{"format", "feudalnav-checkpoint"}, {"step", step}};
  NamedTensors tensors = module_state(*net.impl().model, "model/");
  const auto params = net.impl().model->parameters();
  std::vector<std::int64_t> steps;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto it = adam.state().find(c10::guts::to_string(params[i].unsafeGetTensorImpl()));
    if (it == adam.state().end()) {
      steps.push_back(-1);  // no step has touched it yet
      continue;
    }
    auto& st = static_cast<torch::optim::AdamParamState&>(*it->second);
    steps.push_back(st.step());
    tensors.emplace_back("adam/" + std::to_string(i) + "/exp_avg", st.exp_avg());
    tensors.emplace_back("adam/" + std::to_string(i) + "/exp_avg_sq", st.exp_avg_sq());
  }
  meta["adam_steps"] = steps;
  if (extra.save) extra.save(meta, tensors);
  write_weight_file(path, meta, tensors);
}

/// Loads a checkpoint if there is one; returns the step it was taken after (0 = none).
int read_checkpoint(const std::string& path, Net& net, torch::optim::Adam& adam, const Extra& extra) {
  if (path.empty() || !std::filesystem::exists(path)) return 0;
  try {
    const WeightFile file = read_weight_file(path);
    if (file.meta.value("format", std::string()) != "feudalnav-checkpoint")
      throw std::runtime_error("it is not a training checkpoint (meta.format)");
    std::vector<std::string> used;
    load_module_state(*net.impl().model, file, "model/", used);
    const auto params = net.impl().model->parameters();
    const nlohmann::json& steps = file.meta.value("adam_steps", nlohmann::json());
    if (!steps.is_array() || steps.size() != params.size())
      throw std::runtime_error("its adam_steps do not list one step count per parameter");
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (!steps[i].is_number_integer()) throw std::runtime_error("its adam_steps hold a value that is not a number");
      const std::int64_t n = steps[i].get<std::int64_t>();
      if (n < 0) continue;
      const std::string base = "adam/" + std::to_string(i) + "/";
      auto st = std::make_unique<torch::optim::AdamParamState>();
      st->step(n);
      torch::Tensor avg = torch::zeros_like(params[i]), avg_sq = torch::zeros_like(params[i]);
      restore(avg, checkpoint_tensor(file, base + "exp_avg", used), base + "exp_avg");
      restore(avg_sq, checkpoint_tensor(file, base + "exp_avg_sq", used), base + "exp_avg_sq");
      st->exp_avg(avg);
      st->exp_avg_sq(avg_sq);
      adam.state()[c10::guts::to_string(params[i].unsafeGetTensorImpl())] = std::move(st);
    }
    if (extra.load) extra.load(file, used);
    refuse_unused(file, used);
    return int(checkpoint_number(file, "step"));
  } catch (const std::exception& e) {
    throw std::runtime_error("checkpoint " + path + " cannot be resumed (" + std::string(e.what()) +
                             "); delete it or pass --restart to start again (was it made with another variant, size "
                             "or head?)");
  }
}

/// The optimisation loop shared by the trainers: `loss_of(rows, step)` gives a
/// batch's loss; `after_step()` runs after each optimiser step (momentum updates).
double optimise(Net& net, int count, const std::vector<int>& pool, const TrainOptions& o,
                const std::function<torch::Tensor(const std::vector<int>&, std::mt19937_64&)>& loss_of,
                const std::function<void()>& after_step = {}, const Extra& extra = {}) {
  if (count < 2) throw std::invalid_argument("training needs at least 2 samples");
  if (!pool.empty() && pool.size() < 2) throw std::invalid_argument("training needs at least 2 rows to draw from");
  keep_freed_memory();
  // oneDNN is off for inference (its kernels depend on the batch's make-up,
  // net.cpp); training has no such constraint and gains from it.
  struct OneDnn {
    OneDnn() { at::globalContext().setUserEnabledMkldnn(true); }
    ~OneDnn() { at::globalContext().setUserEnabledMkldnn(false); }
  } onednn;
  auto& model = net.impl().model;
  model->train();
  torch::optim::Adam adam(model->parameters(),
                          torch::optim::AdamOptions(o.learning_rate).weight_decay(o.weight_decay));
  const int first = read_checkpoint(o.checkpoint, net, adam, extra) + 1;
  if (o.resumed) o.resumed(first - 1);
  double window = 0, last = 0;
  int in_window = 0;
  for (int step = first; step <= o.steps; ++step) {
    std::mt19937_64 rng = step_generator(o.seed, step);
    std::uniform_int_distribution<std::size_t> pick(0, pool.empty() ? std::size_t(count - 1) : pool.size() - 1);
    std::vector<int> rows(std::size_t(std::max(2, o.batch)));
    for (auto& r : rows) r = pool.empty() ? int(pick(rng)) : pool[pick(rng)];
    adam.zero_grad();
    torch::Tensor loss = loss_of(rows, rng);
    loss.backward();
    adam.step();
    if (after_step) after_step();
    const double value = loss.item<double>();
    if (!std::isfinite(value))
      throw std::runtime_error("training diverged: the loss is " + std::to_string(value) + " at step " +
                               std::to_string(step) + " (a click or frame outside its range in the data?)");
    window += value;
    ++in_window;
    if (step % std::max(1, o.report_every) == 0 || step == o.steps) {
      last = window / in_window;
      if (o.progress) o.progress(step, last);
      window = 0;
      in_window = 0;
    }
    if (!o.checkpoint.empty() && (step % std::max(1, o.checkpoint_every) == 0 || step == o.steps))
      write_checkpoint(o.checkpoint, net, adam, step, extra);
  }
  model->eval();
  return last;
}

/// The momentum ("key") encoder: a copy of the net's weights that trails them.
class MomentumEncoder {
 public:
  explicit MomentumEncoder(Net& net) : spec_(net.spec()), key_(spec_, 0) {
    copy_from(net, 0.0);
    key_.impl().model->train();  // batch statistics, as the query encoder's
  }
  void copy_from(Net& net, double m) {
    torch::NoGradGuard no_grad;
    auto q = net.impl().model->parameters(), k = key_.impl().model->parameters();
    for (std::size_t i = 0; i < q.size(); ++i) k[i].mul_(m).add_(q[i].detach(), 1.0 - m);
    auto qb = net.impl().model->buffers(), kb = key_.impl().model->buffers();
    for (std::size_t i = 0; i < qb.size(); ++i) kb[i].copy_(qb[i]);
  }
  torch::Tensor keys(const torch::Tensor& x) {
    torch::NoGradGuard no_grad;
    return unit(key_.impl().model->forward(x));
  }
  void save(NamedTensors& tensors) const {
    for (auto& t : module_state(*key_.impl().model, "key_encoder/")) tensors.push_back(std::move(t));
  }
  void load(const WeightFile& file, std::vector<std::string>& used) {
    load_module_state(*key_.impl().model, file, "key_encoder/", used);
  }

 private:
  NetSpec spec_;
  Net key_;
};

}  // namespace

// Cross-entropy against a Gaussian over the bins around each click (sigma
// 0.75 bin): neighbouring bins share the credit, so a click on a bin's edge
// does not teach that the bin next to it is wrong.
static torch::Tensor heatmap_loss(const torch::Tensor& logits, const torch::Tensor& clicks, const NetSpec& s) {
  const long n = clicks.size(0), bx = s.bins_x, by = s.bins_y;
  const torch::Tensor xs = (torch::arange(bx, torch::kFloat) + 0.5) / double(bx);  // bin centres, fractions
  const torch::Tensor ys = (torch::arange(by, torch::kFloat) + 0.5) / double(by);
  const double sigma_x = 0.75 / double(bx), sigma_y = 0.75 / double(by);
  const torch::Tensor dx = (xs.view({1, 1, bx}) - clicks.select(1, 0).view({n, 1, 1})) / sigma_x;
  const torch::Tensor dy = (ys.view({1, by, 1}) - clicks.select(1, 1).view({n, 1, 1})) / sigma_y;
  torch::Tensor q = torch::exp(-0.5 * (dx * dx + dy * dy)).view({n, bx * by});
  q = q / q.sum(1, true);
  return -(q * torch::log_softmax(logits, 1)).sum(1).mean();
}

std::mt19937_64 step_generator(std::uint64_t seed, int step) {
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(step), 0x9e3779b9u};
  return std::mt19937_64(seq);
}

double train_waynet(Net& net, int count, const BatchFill& fill, const std::vector<float>& targets, const TrainOptions& o,
                    const std::vector<int>& rows) {
  const NetSpec& s = net.spec();
  if (s.kind != "waynet") throw std::invalid_argument("train_waynet needs a waynet, got a " + s.kind);
  if (targets.size() != 2 * std::size_t(count))
    throw std::invalid_argument("train_waynet: " + std::to_string(targets.size()) + " target floats for " +
                                std::to_string(count) + " samples (2 each expected)");
  torch::manual_seed(o.seed);
  return optimise(net, count, rows, o, [&](const std::vector<int>& batch, std::mt19937_64&) {
    torch::Tensor y = torch::empty({long(batch.size()), 2});
    for (std::size_t i = 0; i < batch.size(); ++i)
      for (int k = 0; k < 2; ++k) y[long(i)][k] = targets[std::size_t(batch[i]) * 2 + std::size_t(k)];
    if (s.heatmap()) return heatmap_loss(net.impl().model->forward(batch_of(fill, batch, s)), y, s);
    return torch::mse_loss(net.impl().outputs(batch_of(fill, batch, s), s), y);
  });
}

double train_waynet(Net& net, const std::vector<float>& inputs, const std::vector<float>& targets, const TrainOptions& o) {
  const std::size_t n = sample_size(net.spec());
  if (inputs.size() % n != 0)
    throw std::invalid_argument("train_waynet: " + std::to_string(inputs.size()) + " input floats are not whole samples");
  const BatchFill fill = [&](const std::vector<int>& rows, float* out) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::copy_n(inputs.begin() + long(std::size_t(rows[i]) * n), n, out + i * n);
  };
  return train_waynet(net, int(inputs.size() / n), fill, targets, o);
}

double train_bc(Net& net, const BatchFill& fill, const std::vector<int>& labels, const std::vector<int>& starts,
                int window, const TrainOptions& o) {
  const NetSpec& s = net.spec();
  if (s.kind != "bc") throw std::invalid_argument("train_bc needs a bc net, got a " + s.kind);
  if (window < 1) throw std::invalid_argument("train_bc: a window of at least 1 frame");
  for (int start : starts)
    if (start < 0 || std::size_t(start) + std::size_t(window) > labels.size())
      throw std::invalid_argument("train_bc: window start " + std::to_string(start) + " runs past the " +
                                  std::to_string(labels.size()) + " labelled frames");
  torch::manual_seed(o.seed);
  auto& m = net.impl().model;
  return optimise(net, int(labels.size()), starts, o, [&](const std::vector<int>& batch, std::mt19937_64&) {
    const long b = long(batch.size()), l = window;
    std::vector<int> frames;  // window-major: b windows of l frames
    std::vector<std::int64_t> target;
    for (int start : batch)
      for (int k = 0; k < window; ++k) frames.push_back(start + k), target.push_back(labels[std::size_t(start + k)]);
    const torch::Tensor features = m->forward(batch_of(fill, frames, s)).view({b, l, s.hidden});
    torch::Tensor h = torch::zeros({b, s.hidden});
    std::vector<torch::Tensor> scores;
    for (long k = 0; k < l; ++k) {
      h = m->gru(features.select(1, k), h);
      scores.push_back(m->policy(h));
    }
    const torch::Tensor y = torch::from_blob(target.data(), {b, l}, torch::kLong).clone();
    return F::cross_entropy(torch::stack(scores, 1).view({b * l, s.outputs}), y.view({b * l}),
                            F::CrossEntropyFuncOptions().ignore_index(-1));
  });
}

double train_encoder(Net& net, int count, const BatchFill& fill, const std::function<int(int, std::mt19937_64&)>& positive,
                     const TrainOptions& o, const ContrastiveOptions& c, const std::vector<int>& anchors) {
  const NetSpec& s = net.spec();
  if (s.kind != "encoder") throw std::invalid_argument("train_encoder needs an encoder, got a " + s.kind);
  if (c.method != "smog" && c.method != "moco" && c.method != "simple")
    throw std::invalid_argument("contrastive method must be smog, moco or simple, got '" + c.method + "'");
  torch::manual_seed(o.seed);
  const double tau = c.temperature;
  auto positives = [&](const std::vector<int>& rows, std::mt19937_64& rng) {
    std::vector<int> pos(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      pos[i] = positive(rows[i], rng);
      if (pos[i] < 0 || pos[i] >= count) throw std::invalid_argument("train_encoder: positive index out of range");
    }
    return pos;
  };
  auto raw = [&](const torch::Tensor& x) { return net.impl().model->forward(x); };
  if (c.method == "simple") {
    return optimise(net, count, anchors, o, [&](const std::vector<int>& rows, std::mt19937_64& rng) {
      const torch::Tensor a = unit(raw(batch_of(fill, rows, s))), b = unit(raw(batch_of(fill, positives(rows, rng), s)));
      return F::cross_entropy(torch::matmul(a, b.t()) / tau, torch::arange(long(rows.size())));
    });
  }
  MomentumEncoder key(net);
  Extra extra;
  if (c.method == "moco") {
    // Queue of past keys (negatives); filled with the first batches' keys as they come.
    torch::Tensor queue = torch::zeros({std::max(1, c.queue), s.outputs});
    long filled = 0, head = 0;
    extra.save = [&](nlohmann::json& meta, NamedTensors& tensors) {
      key.save(tensors);
      tensors.emplace_back("queue", queue);
      meta["queue_filled"] = filled, meta["queue_head"] = head;
    };
    extra.load = [&](const WeightFile& file, std::vector<std::string>& used) {
      key.load(file, used);
      restore(queue, checkpoint_tensor(file, "queue", used), "queue");
      filled = long(checkpoint_number(file, "queue_filled")), head = long(checkpoint_number(file, "queue_head"));
      if (filled < 0 || filled > queue.size(0) || head < 0 || head >= queue.size(0))
        throw std::runtime_error("its queue_filled or queue_head is outside the queue");
    };
    return optimise(
        net, count, anchors, o,
        [&](const std::vector<int>& rows, std::mt19937_64& rng) {
          const torch::Tensor q = unit(raw(batch_of(fill, rows, s)));
          const torch::Tensor k = key.keys(batch_of(fill, positives(rows, rng), s));
          const torch::Tensor pos = (q * k).sum(1, true);
          torch::Tensor logits = filled > 0 ? torch::cat({pos, torch::matmul(q, queue.narrow(0, 0, filled).clone().t())}, 1) : pos;  // a copy: the queue changes below
          // With an empty queue, the batch's other keys stand in as negatives.
          if (filled == 0) logits = torch::matmul(q, k.t());
          const torch::Tensor target = filled == 0 ? torch::arange(long(rows.size())) : torch::zeros({long(rows.size())}, torch::kLong);
          const torch::Tensor loss = F::cross_entropy(logits / tau, target);
          for (long i = 0; i < k.size(0); ++i) {  // enqueue
            queue[head].copy_(k[i]);
            head = (head + 1) % queue.size(0);
            filled = std::min<long>(filled + 1, queue.size(0));
          }
          return loss;
        },
        [&] { key.copy_from(net, c.momentum); }, extra);
  }
  // SMoG: groups initialised from the first batch's keys, updated by momentum from the keys assigned to them.
  torch::Tensor groups = torch::zeros({std::max(1, c.groups), s.outputs});
  bool groups_ready = false;
  extra.save = [&](nlohmann::json& meta, NamedTensors& tensors) {
    key.save(tensors);
    tensors.emplace_back("groups", groups);
    meta["groups_ready"] = groups_ready;
  };
  extra.load = [&](const WeightFile& file, std::vector<std::string>& used) {
    key.load(file, used);
    restore(groups, checkpoint_tensor(file, "groups", used), "groups");
    if (!file.meta.contains("groups_ready") || !file.meta["groups_ready"].is_boolean())
      throw std::runtime_error("its meta has no true/false 'groups_ready'");
    groups_ready = file.meta["groups_ready"].get<bool>();
  };
  return optimise(
      net, count, anchors, o,
      [&](const std::vector<int>& rows, std::mt19937_64& rng) {
        const torch::Tensor q = unit(raw(batch_of(fill, rows, s)));
        const torch::Tensor k = key.keys(batch_of(fill, positives(rows, rng), s));
        if (!groups_ready) {
          // Seed every group with a key (cycling through the batch, slightly perturbed so that they differ).
          torch::NoGradGuard no_grad;
          for (long g = 0; g < groups.size(0); ++g) groups[g].copy_(k[g % k.size(0)] + 0.01 * torch::randn({s.outputs}));
          groups = unit(groups);
          groups_ready = true;
        }
        const torch::Tensor assigned = torch::matmul(k, groups.t()).argmax(1);
        const torch::Tensor instance = F::cross_entropy(torch::matmul(q, k.t()) / tau, torch::arange(long(rows.size())));
        const torch::Tensor group = F::cross_entropy(torch::matmul(q, groups.t()) / tau, assigned);
        {
          torch::NoGradGuard no_grad;
          const torch::Tensor sums = torch::zeros_like(groups).index_add_(0, assigned, k);
          const torch::Tensor hits = torch::zeros({groups.size(0)}).index_add_(0, assigned, torch::ones({k.size(0)}));
          const torch::Tensor used = hits > 0;
          const torch::Tensor means = sums / hits.clamp_min(1).unsqueeze(1);
          const torch::Tensor moved = unit(c.group_momentum * groups + (1 - c.group_momentum) * means);
          groups = torch::where(used.unsqueeze(1), moved, groups);
        }
        return c.group_weight * group + (1 - c.group_weight) * instance;
      },
      [&] { key.copy_from(net, c.momentum); }, extra);
}

double train_encoder(Net& net, const std::vector<float>& inputs, const std::vector<int>& positive, const TrainOptions& o,
                     double temperature) {
  const std::size_t n = sample_size(net.spec());
  if (inputs.size() % n != 0 || positive.size() != inputs.size() / n)
    throw std::invalid_argument("train_encoder: one positive index per sample expected");
  const BatchFill fill = [&](const std::vector<int>& rows, float* out) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::copy_n(inputs.begin() + long(std::size_t(rows[i]) * n), n, out + i * n);
  };
  ContrastiveOptions c;
  c.method = "simple";
  c.temperature = temperature;
  return train_encoder(net, int(positive.size()), fill, [&](int row, std::mt19937_64&) { return positive[std::size_t(row)]; },
                       o, c);
}

}  // namespace fn::nets
