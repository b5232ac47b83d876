#include "resnet.hpp"

namespace fn::nets {

namespace nn = torch::nn;

BasicBlockImpl::BasicBlockImpl(int in, int out, int stride) {
  conv1 = register_module("conv1", nn::Conv2d(nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false)));
  bn1 = register_module("bn1", nn::BatchNorm2d(out));
  conv2 = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(out, out, 3).padding(1).bias(false)));
  bn2 = register_module("bn2", nn::BatchNorm2d(out));
  if (stride != 1 || in != out)
    downsample = register_module(
        "downsample", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, out, 1).stride(stride).bias(false)),
                                     nn::BatchNorm2d(out)));
}

torch::Tensor BasicBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = torch::relu(bn1(conv1(x)));
  y = bn2(conv2(y));
  return torch::relu(y + (downsample ? downsample->forward(x) : x));
}

ResNet18Impl::ResNet18Impl(const NetSpec& spec) {
  const int w = spec.width;
  stem = register_module("stem", nn::Conv2d(nn::Conv2dOptions(spec.input_channels(), w, 7).stride(2).padding(3).bias(false)));
  stem_bn = register_module("stem_bn", nn::BatchNorm2d(w));
  nn::Sequential s;
  int in = w;
  for (int stage = 0; stage < 4; ++stage) {
    const int out = w << stage;
    s->push_back(BasicBlock(in, out, stage == 0 ? 1 : 2));
    s->push_back(BasicBlock(out, out, 1));
    in = out;
  }
  stages = register_module("stages", s);
  head = register_module("head", nn::Linear(in, spec.head_size()));
  if (spec.kind == "bc") {
    gru = register_module("gru", nn::GRUCell(spec.hidden, spec.hidden));
    policy = register_module("policy", nn::Linear(spec.hidden, spec.outputs));
  }
}

namespace {
torch::Tensor backbone(ResNet18Impl& m, const torch::Tensor& x) {
  torch::Tensor y = torch::relu(m.stem_bn(m.stem(x)));
  y = torch::max_pool2d(y, 3, 2, 1);
  y = m.stages->forward(y);
  return torch::adaptive_avg_pool2d(y, {1, 1}).flatten(1);
}
}  // namespace

torch::Tensor ResNet18Impl::forward(const torch::Tensor& x) { return head(backbone(*this, x)); }

torch::Tensor ResNet18Impl::forward_per_sample_exact(const torch::Tensor& x) {
  // With oneDNN off the convolutions compute each sample on its own (im2col +
  // GEMM per sample). The head runs row by row so that it cannot depend on
  // the batch either; whether a batched GEMM of that size would differ was not
  // measured apart (oneDNN alone made the batched test fail).
  const torch::Tensor f = backbone(*this, x);
  std::vector<torch::Tensor> rows;
  for (long i = 0; i < f.size(0); ++i) rows.push_back(head(f.narrow(0, i, 1)));
  return torch::cat(rows, 0);
}

torch::Tensor heatmap_click(const torch::Tensor& logits, const NetSpec& spec) {
  const torch::Tensor p = torch::softmax(logits.detach().to(torch::kFloat), 1).contiguous();
  const long n = p.size(0), bx = spec.bins_x, by = spec.bins_y;
  torch::Tensor out = torch::empty({n, 2});
  const float* pp = p.data_ptr<float>();
  for (long i = 0; i < n; ++i) {
    const float* row = pp + i * bx * by;
    const long best = long(std::max_element(row, row + bx * by) - row);  // first maximum: deterministic
    const long cx = best % bx, cy = best / bx;
    double sum = 0, sx = 0, sy = 0;
    for (long y = std::max(0L, cy - 1); y <= std::min(by - 1, cy + 1); ++y)
      for (long x = std::max(0L, cx - 1); x <= std::min(bx - 1, cx + 1); ++x) {
        const double w = row[y * bx + x];
        sum += w, sx += w * (double(x) + 0.5), sy += w * (double(y) + 0.5);
      }
    out[i][0] = float(sx / sum / double(bx));
    out[i][1] = float(sy / sum / double(by));
  }
  return out;
}

}  // namespace fn::nets
