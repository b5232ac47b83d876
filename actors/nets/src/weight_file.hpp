// FeudalNav's weight files: named tensors and a JSON header, in a layout this
// project reads itself. A model file carries no code: nothing in it is
// parsed by libtorch (whose TorchScript parser a 10 kB file can crash), and
// every size is checked against the file before anything is allocated.
//
// Layout (little-endian):
//   bytes 0-7    magic "FNWEIGHT"
//   bytes 8-11   format version (1)
//   bytes 12-15  header length H (at most kMaxHeaderBytes)
//   H bytes      JSON: {"meta": {...}, "tensors": [{"name", "dtype": "f32"|"i64",
//                "shape": [...], "offset", "bytes"}, ...]}
//   the rest     tensor data; each tensor's offset counts from here
//
// Private to nets/src: libtorch headers stay out of the rest of the project.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

namespace fn::nets {

/// The largest weight file read (the paper's full ResNet-18 WayNet is about 45 MB).
constexpr std::size_t kMaxWeightFileBytes = std::size_t(512) << 20;
/// The largest JSON header (a ResNet-18 names about 120 tensors in 20 kB).
constexpr std::size_t kMaxHeaderBytes = std::size_t(1) << 20;

/// A weight file's contents: its header's "meta" object and its tensors by name.
struct WeightFile {
  nlohmann::json meta = nlohmann::json::object();
  std::map<std::string, torch::Tensor> tensors;
};

/// Named tensors in the order they are written.
using NamedTensors = std::vector<std::pair<std::string, torch::Tensor>>;

/// Writes `meta` and `tensors` (float32 or int64, any layout; written
/// contiguous) to `path` atomically (a temporary file, then rename).
void write_weight_file(const std::string& path, const nlohmann::json& meta, const NamedTensors& tensors);

/// Reads a weight file. Throws std::runtime_error naming `path` and the
/// first fault: not a regular file, too large, not this format, a header
/// that is not the JSON above, a tensor whose bytes do not match its shape
/// or reach past the end of the file, a name given twice.
WeightFile read_weight_file(const std::string& path);

/// True when `bytes` begin with the weight file's magic.
bool is_weight_file(const std::string& bytes);

/// A module's parameters and buffers, each name prefixed with `prefix`.
NamedTensors module_state(const torch::nn::Module& module, const std::string& prefix = "");

/// Copies `file`'s tensors named `prefix` + each parameter or buffer name
/// into `module`. Every one must be there with exactly the module's shape
/// and type; throws std::runtime_error naming the first that is not.
/// Each name used is added to `used`.
void load_module_state(torch::nn::Module& module, const WeightFile& file, const std::string& prefix,
                       std::vector<std::string>& used);

/// Throws std::runtime_error naming a tensor of `file` that is not in `used`
/// (a file made for another network).
void refuse_unused(const WeightFile& file, const std::vector<std::string>& used);

}  // namespace fn::nets
