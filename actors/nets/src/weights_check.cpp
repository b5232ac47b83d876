#include "weights_check.hpp"

#include <caffe2/serialize/inline_container.h>

#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fn::nets {
namespace {

struct TensorKind {
  std::vector<std::int64_t> sizes;
  c10::ScalarType type;
};

std::map<std::string, TensorKind> tensors_of(const torch::nn::Module& module) {
  std::map<std::string, TensorKind> out;
  for (const auto& p : module.named_parameters(true)) out[p.key()] = {p.value().sizes().vec(), p.value().scalar_type()};
  for (const auto& b : module.named_buffers(true)) out[b.key()] = {b.value().sizes().vec(), b.value().scalar_type()};
  return out;
}

std::string shape_text(const TensorKind& t) {
  std::ostringstream s;
  s << c10::toString(t.type) << " [";
  for (std::size_t i = 0; i < t.sizes.size(); ++i) s << (i ? ", " : "") << t.sizes[i];
  s << "]";
  return s.str();
}

}  // namespace

std::string torch_error_text(const std::exception& e, std::size_t limit) {
  const auto* c10_error = dynamic_cast<const c10::Error*>(&e);
  std::string text = c10_error ? c10_error->what_without_backtrace() : e.what();
  // Some libtorch errors still carry "Exception raised from ..." lines; the first line says what went wrong.
  if (const auto cut = text.find("\nException raised from"); cut != std::string::npos) text.resize(cut);
  if (text.size() > limit) text = text.substr(0, limit) + "...";
  return text;
}

std::size_t load_exact(torch::nn::Module& module, torch::serialize::InputArchive& archive) {
  const auto expected = tensors_of(module);
  try {
    module.load(archive);
  } catch (const std::exception& e) {
    throw std::runtime_error("weights do not fit its spec (" + torch_error_text(e) + ")");
  }
  std::size_t bytes = 0;
  for (const auto& [name, got] : tensors_of(module)) {
    const auto want = expected.find(name);
    if (want == expected.end()) throw std::runtime_error("holds a tensor '" + name + "' its spec has no place for");
    if (got.sizes != want->second.sizes || got.type != want->second.type)
      throw std::runtime_error("tensor '" + name + "' is " + shape_text(got) + " in the file, its spec needs " +
                               shape_text(want->second));
    std::int64_t n = 1;
    for (const auto s : got.sizes) n *= s;
    bytes += std::size_t(n) * c10::elementSize(got.type);
  }
  return bytes;
}

void check_tensor_data_size(const std::string& path, std::size_t bytes) {
  std::size_t stored = 0;
  try {
    caffe2::serialize::PyTorchStreamReader reader(path);
    for (const std::string& record : reader.getAllRecords()) {
      // Tensor data entries are "data/N" below the archive's top folder (which the reader may or may not strip).
      const auto slash = record.rfind('/');
      if (slash == std::string::npos) continue;
      const std::string folder = record.substr(0, slash);
      if (folder != "data" && (folder.size() < 5 || folder.compare(folder.size() - 5, 5, "/data") != 0)) continue;
      stored += std::get<1>(reader.getRecord(record));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("its archive cannot be read (" + torch_error_text(e) + ")");
  }
  if (stored != bytes)
    throw std::runtime_error("its tensor data is " + std::to_string(stored) + " bytes, its weights need " +
                             std::to_string(bytes) + " (cut short or altered)");
}

}  // namespace fn::nets
