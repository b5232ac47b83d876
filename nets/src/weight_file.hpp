// FeudalNav's weight files as libtorch tensors: named tensors and a JSON
// header (the layout and its checks: weight_format.hpp), for models and
// training checkpoints.
// Private to nets/src: libtorch headers stay out of the rest of the project.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "weight_format.hpp"

namespace fn::nets {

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
