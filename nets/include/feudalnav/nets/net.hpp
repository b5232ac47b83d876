// The project's learned networks behind a plain C++ interface (no libtorch
// in this header): a ResNet-18 whose first layer takes a variant's channels
// and whose head gives a few numbers. The same network serves as the
// mid-level manager's WayNet (2 outputs: the click pixel, as fractions of the
// image) and as the high-level manager's encoder (D outputs: features). A
// WayNet's head either regresses the pixel or scores a grid of bins over the
// image (a heatmap); the heatmap's click is its most likely bin, refined by the
// probabilities around it: a mode, where regression gives the mean of clicks.
// The behaviour-cloning baseline (kind "bc") is the same ResNet-18 feeding a
// GRU whose state carries the episode so far; it scores the demonstrator's
// action choices and runs one observation at a time (step()).
//
// A model file is a libtorch archive holding the weights and the NetSpec, so
// that a graph names only the file and the file says what it is.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fn::nets {

/// What a network is: enough to rebuild it before loading its weights.
struct NetSpec {
  std::string kind = "waynet";    ///< "waynet" (click pixel), "encoder" (features) or "bc" (action scores)
  std::string variant = "rgbd";   ///< input variant name (see input_channels())
  int width = 32;                 ///< channels of the first ResNet stage (64 = the paper's full width)
  int input_height = 96;          ///< input image size the network expects, pixels
  int input_width = 128;
  int outputs = 2;                ///< 2 for WayNet; feature dimension for an encoder; choices for bc
  int hidden = 0;                 ///< bc: GRU state size (also the image features' size); 0 otherwise
  int bins_x = 0;                 ///< WayNet heatmap head: bins across and down the image (0 = regression)
  int bins_y = 0;
  bool heatmap() const { return bins_x > 0; }
  /// Raw head size: outputs, bins_x * bins_y for a heatmap, hidden for bc.
  int head_size() const { return heatmap() ? bins_x * bins_y : kind == "bc" ? hidden : outputs; }
  /// Channels of the input: rgb 3, rgbd 4, rgbd3 12, rgbd_mpm 7, rgbd_mpm3 21.
  int input_channels() const;
  /// Throws std::invalid_argument with what is wrong.
  void check() const;
};

/// The input variants of the paper's Table 2 (and the encoder's rgb).
const std::vector<std::string>& variant_names();
/// Channels of one observation in a variant (rgb 3, rgbd 4, rgbd_mpm 7) and
/// how many consecutive observations it stacks (1 or 3).
int variant_frame_channels(const std::string& variant);
int variant_frames(const std::string& variant);
bool variant_has_map(const std::string& variant);

/// A network ready for inference. forward() is const and may be called from
/// several threads at once (no gradients, eval mode).
class Net {
 public:
  /// A freshly initialised network (weights from `seed`), for training.
  Net(const NetSpec& spec, std::uint64_t seed);
  ~Net();
  Net(const Net&) = delete;
  Net& operator=(const Net&) = delete;

  /// Loads a model file; throws std::runtime_error naming the file and what is wrong.
  static std::shared_ptr<Net> load(const std::string& path);
  /// Converts a model file in the libtorch archive format FeudalNav wrote
  /// before its weight files into a weight file at `out` (which may be `in`),
  /// checking it against its spec as load() does. Reads no code from the
  /// archive; meant for one's own old model files. Throws std::runtime_error.
  static void convert_legacy(const std::string& in, const std::string& out);
  /// Writes the weights and spec to `path` as a FeudalNav weight file (named
  /// tensors and a JSON header, no code), atomically: a temporary file, then rename.
  void save(const std::string& path) const;

  const NetSpec& spec() const { return spec_; }
  /// `batch` inputs, each input_channels() x input_height x input_width floats
  /// (channel-major), to `batch` x outputs floats. WayNet outputs are in [0, 1];
  /// encoder features have length sqrt(outputs), so the MSE of two features is
  /// 2 - 2 cos(angle) whatever the dimension (alpha is on that scale).
  /// Not for kind bc, which needs its state: see step().
  void forward(const float* input, int batch, float* output) const;

  /// Kind bc: one observation (input_channels() x H x W floats) advances the
  /// GRU state `hidden` (spec().hidden floats, zeros at an episode's start;
  /// updated in place) and writes the choices' scores (outputs floats, logits).
  void step(const float* input, float* hidden, float* scores) const;

  /// libtorch internals, for the training code only (nets/src).
  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  NetSpec spec_;
  std::unique_ptr<Impl> impl_;
};

/// Threads libtorch may use inside one forward pass (the executor's budget).
/// Also calls keep_freed_memory().
void set_torch_threads(int threads);

/// Tells the C allocator to keep freed blocks instead of unmapping them
/// (process-wide, idempotent): libtorch's per-pass tensors otherwise
/// page-fault in on every pass. Called by set_torch_threads and the trainers.
void keep_freed_memory();

}  // namespace fn::nets
