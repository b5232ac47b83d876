// ResNet-18 (He et al. 2016) with a configurable first-stage width, input
// channels and output size, in libtorch. Private to nets/src: libtorch
// headers stay out of the rest of the project.
#pragma once

#include <torch/torch.h>

#include "feudalnav/nets/net.hpp"

namespace fn::nets {

struct BasicBlockImpl : torch::nn::Module {
  BasicBlockImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr};
  torch::nn::Sequential downsample{nullptr};
};
TORCH_MODULE(BasicBlock);

struct ResNet18Impl : torch::nn::Module {
  explicit ResNet18Impl(const NetSpec& spec);
  /// Raw head outputs (no squashing).
  torch::Tensor forward(const torch::Tensor& x);
  /// The same, computing each sample exactly as a batch of one would (for
  /// inference: a batch's make-up must not change a pipeline's numbers).
  torch::Tensor forward_per_sample_exact(const torch::Tensor& x);
  torch::nn::Conv2d stem{nullptr};
  torch::nn::BatchNorm2d stem_bn{nullptr};
  torch::nn::Sequential stages{nullptr};
  torch::nn::Linear head{nullptr};
};
TORCH_MODULE(ResNet18);

struct Net::Impl {
  explicit Impl(const NetSpec& spec) : model(spec) {}
  ResNet18 model;
  /// What forward() returns for this kind: sigmoid for WayNet; for an encoder
  /// the features scaled to length sqrt(D), so that the MSE of two is 2 - 2 cos.
  torch::Tensor outputs(const torch::Tensor& x, const NetSpec& spec, bool exact = false) {
    torch::Tensor y = exact ? model->forward_per_sample_exact(x) : model->forward(x);
    if (spec.kind == "waynet") return torch::sigmoid(y);
    return torch::nn::functional::normalize(y, torch::nn::functional::NormalizeFuncOptions().dim(1)) *
           std::sqrt(double(spec.outputs));
  }
};

}  // namespace fn::nets
