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
/// Throws std::runtime_error naming the first tensor that differs (the caller
/// adds the file's name).
void load_exact(torch::nn::Module& module, torch::serialize::InputArchive& archive);

/// Throws std::runtime_error unless every tensor stored in the model archive
/// `bytes` (a file's contents) lies inside its storage, and every storage
/// inside its own data entry (data/0, data/1, ...). Reads the archive's pickle
/// with libtorch's unpickler, noting which entry each storage is built on.
void check_tensor_storage(const std::string& bytes);

}  // namespace fn::nets
