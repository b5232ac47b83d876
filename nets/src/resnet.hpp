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
  // Kind bc only: the recurrent policy on top of the image features.
  torch::nn::GRUCell gru{nullptr};
  torch::nn::Linear policy{nullptr};
};
TORCH_MODULE(ResNet18);

/// A heatmap head's click: the most likely bin, moved to the probability-
/// weighted mean of the bins in its 3 x 3 neighbourhood, as fractions of the
/// image (bin centres at (i + 0.5) / bins). `logits` is batch x (bins_x * bins_y), row-major.
torch::Tensor heatmap_click(const torch::Tensor& logits, const NetSpec& spec);

struct Net::Impl {
  explicit Impl(const NetSpec& spec) : model(spec) {}
  ResNet18 model;
  /// What forward() returns for this kind: for WayNet the click as fractions
  /// of the image (sigmoid of a regression; a heatmap's mode); for an encoder
  /// the features scaled to length sqrt(D), so that the MSE of two is 2 - 2 cos.
  torch::Tensor outputs(const torch::Tensor& x, const NetSpec& spec, bool exact = false) {
    torch::Tensor y = exact ? model->forward_per_sample_exact(x) : model->forward(x);
    if (spec.heatmap()) return heatmap_click(y, spec);
    if (spec.kind == "waynet") return torch::sigmoid(y);
    return torch::nn::functional::normalize(y, torch::nn::functional::NormalizeFuncOptions().dim(1)) *
           std::sqrt(double(spec.outputs));
  }
};

}  // namespace fn::nets
