// Loading weights that are exactly what a module expects. libtorch's
// Module::load takes whatever tensor an archive holds under a parameter's
// name (another shape, another type), and sizes each tensor by the count in
// its pickle rather than by its data entry, so a hostile or damaged file would
// otherwise run with the wrong shapes or read past the end of its data.
// Private to nets/src: libtorch headers stay out of the rest of the project.
#pragma once

#include <cstddef>
#include <string>

#include <torch/torch.h>

namespace fn::nets {

/// Loads `module`'s parameters and buffers from `archive`, then refuses the
/// result unless every tensor has the shape and type the module had before.
/// Returns the bytes those tensors hold. Throws std::runtime_error naming the
/// first tensor that differs (the caller adds the file's name).
std::size_t load_exact(torch::nn::Module& module, torch::serialize::InputArchive& archive);

/// Throws std::runtime_error unless the tensor data entries of the archive at
/// `path` (data/0, data/1, ...) hold exactly `bytes` bytes together.
void check_tensor_data_size(const std::string& path, std::size_t bytes);

/// libtorch's error text without its C++ backtrace (the first line or two
/// worth reading), at most `limit` characters.
std::string torch_error_text(const std::exception& e, std::size_t limit = 200);

}  // namespace fn::nets
