#include "weights_check.hpp"

#include "torch_errors.hpp"

#include <caffe2/serialize/inline_container.h>
#include <caffe2/serialize/read_adapter_interface.h>
#include <torch/csrc/jit/api/compilation_unit.h>
#include <torch/csrc/jit/serialization/unpickler.h>

#include <algorithm>
#include <cstring>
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

void load_exact(torch::nn::Module& module, torch::serialize::InputArchive& archive) {
  const auto expected = tensors_of(module);
  try {
    module.load(archive);
  } catch (const std::exception& e) {
    throw std::runtime_error("weights do not fit its spec (" + torch_error_text(e) + ")");
  }
  for (const auto& [name, got] : tensors_of(module)) {
    const auto want = expected.find(name);  // Module::load replaces tensors, never adds any
    if (got.sizes != want->second.sizes || got.type != want->second.type)
      throw std::runtime_error("tensor '" + name + "' is " + shape_text(got) + " in the file, its spec needs " +
                               shape_text(want->second));
  }
  // Laid out as the net's own weights: contiguous from the start of a storage that holds them all.
  // (The pickle sets a tensor's offset and strides, and libtorch does not check them.)
  auto laid_out = [](const std::string& name, const at::Tensor& t) {
    if (!t.is_contiguous() || t.storage_offset() != 0 || t.storage().nbytes() < t.nbytes())
      throw std::runtime_error("tensor '" + name + "' is not laid out as stored weights (offset " +
                               std::to_string(t.storage_offset()) + ", " + std::to_string(t.storage().nbytes()) +
                               " bytes of storage for " + std::to_string(t.nbytes()) + ")");
  };
  for (const auto& p : module.named_parameters(true)) laid_out(p.key(), p.value());
  for (const auto& b : module.named_buffers(true)) laid_out(b.key(), b.value());
}

namespace {

/// The model file's bytes as libtorch's zip reader sees them (read once: both
/// the check and the load then see the same file, even if it is replaced meanwhile).
class BytesReader : public caffe2::serialize::ReadAdapterInterface {
 public:
  explicit BytesReader(const std::string& bytes) : bytes_(bytes) {}
  std::size_t size() const override { return bytes_.size(); }
  std::size_t read(std::uint64_t pos, void* buf, std::size_t n, const char*) const override {
    if (pos >= bytes_.size()) return 0;
    const std::size_t k = std::min<std::size_t>(n, bytes_.size() - std::size_t(pos));
    std::memcpy(buf, bytes_.data() + pos, k);
    return k;
  }

 private:
  const std::string& bytes_;
};

void collect_tensors(const c10::IValue& v, std::vector<at::Tensor>& out, int depth = 0) {
  if (depth > 64) throw std::runtime_error("its objects nest deeper than 64");
  if (v.isTensor()) {
    out.push_back(v.toTensor());
  } else if (v.isGenericDict()) {
    for (const auto& kv : v.toGenericDict()) collect_tensors(kv.value(), out, depth + 1);
  } else if (v.isList()) {
    for (const c10::IValue& x : v.toListRef()) collect_tensors(x, out, depth + 1);
  } else if (v.isTuple()) {
    for (const c10::IValue& x : v.toTupleRef().elements()) collect_tensors(x, out, depth + 1);
  }
}

}  // namespace

void check_tensor_storage(const std::string& bytes) {
  try {
    caffe2::serialize::PyTorchStreamReader reader(std::make_shared<BytesReader>(bytes));
    if (!reader.hasRecord("data.pkl")) throw std::runtime_error("it has no data.pkl");
    auto [pickle, pickle_size] = reader.getRecord("data.pkl");
    std::size_t pos = 0;
    auto read_pickle = [&, size = pickle_size](char* buf, std::size_t n) {
      const std::size_t k = std::min(n, size - pos);
      std::memcpy(buf, static_cast<const char*>(pickle.get()) + pos, k);
      pos += k;
      return k;
    };
    // The pickle's classes (one per module) become empty classes: only the tensors in their state matter here.
    auto unit = std::make_shared<torch::jit::CompilationUnit>();
    std::map<std::string, c10::ClassTypePtr> classes;
    auto resolve = [&](const c10::QualifiedName& name) {
      auto& c = classes[name.qualifiedName()];
      if (!c) c = c10::ClassType::create(name, unit);
      return c10::StrongTypePtr(unit, c);
    };
    std::vector<at::Tensor> tensors;
    auto load_object = [&](const at::StrongTypePtr& type, c10::IValue state) {
      collect_tensors(state, tensors);
      return c10::ivalue::Object::create(type, 0);
    };
    // Each storage's data entry, by the address of the buffer libtorch builds the storage on.
    std::map<const void*, std::pair<std::string, std::size_t>> records;
    auto read_record = [&](const std::string& key) {
      auto [data, size] = reader.getRecord("data/" + key);
      records[data.get()] = {key, size};
      return std::move(data);
    };
    torch::jit::Unpickler unpickler(read_pickle, resolve, load_object, read_record, c10::Device(c10::kCPU));
    collect_tensors(unpickler.parse_ivalue(), tensors);
    for (const at::Tensor& t : tensors) {
      const c10::Storage& storage = t.storage();
      if (t.numel() == 0) continue;
      const auto record = records.find(storage.data());
      if (record == records.end()) throw std::runtime_error("a tensor has no data entry");
      const std::string entry = "data/" + record->second.first;
      if (storage.nbytes() > record->second.second)
        throw std::runtime_error("its tensor data " + entry + " is " + std::to_string(record->second.second) +
                                 " bytes, its header declares " + std::to_string(storage.nbytes()) +
                                 " (cut short or altered)");
      // The tensor's last element, from its offset, sizes and strides, must lie inside that storage.
      std::int64_t last = t.storage_offset();
      for (std::int64_t d = 0; d < t.dim(); ++d) {
        if (t.stride(d) < 0) throw std::runtime_error("a tensor on " + entry + " has a negative stride");
        last += (t.size(d) - 1) * t.stride(d);
      }
      if (t.storage_offset() < 0 || std::size_t(last + 1) * t.element_size() > storage.nbytes())
        throw std::runtime_error("a tensor reaches past the end of its data " + entry + " (offset " +
                                 std::to_string(t.storage_offset()) + ")");
    }
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error("its archive cannot be read (" + torch_error_text(e) + ")");
  }
}

}  // namespace fn::nets
