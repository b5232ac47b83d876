#include "legacy_archive.hpp"

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/api/compilation_unit.h>
#include <torch/csrc/jit/serialization/unpickler.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "torch_errors.hpp"

namespace fn::nets {
namespace {

constexpr std::size_t kMaxPickleBytes = std::size_t(4) << 20;  // a ResNet-18's is about 30 kB

/// The objects' states by object, filled while unpickling.
using States = std::map<const c10::ivalue::Object*, c10::IValue>;

/// Walks an object's state (a dict of attribute name to value): tensors are
/// kept under their dotted names, objects (submodules) are walked in turn,
/// and the root's feudalnav.* settings go into `meta`.
void walk(const c10::IValue& object, const States& states, const std::string& prefix, WeightFile& out, int depth) {
  if (depth > 32) throw std::runtime_error("its modules nest deeper than 32");
  const auto state = states.find(object.toObject().get());
  if (state == states.end() || !state->second.isGenericDict()) return;
  for (const auto& kv : state->second.toGenericDict()) {
    if (!kv.key().isString()) continue;
    const std::string name = kv.key().toStringRef();
    const c10::IValue& v = kv.value();
    if (v.isTensor()) {
      const at::Tensor& t = v.toTensor();
      std::int64_t last = t.storage_offset();  // its last element must lie inside its storage
      for (std::int64_t d = 0; d < t.dim(); ++d) {
        if (t.stride(d) < 0) throw std::runtime_error("tensor '" + prefix + name + "' has a negative stride");
        last += (t.size(d) - 1) * t.stride(d);
      }
      if (t.numel() > 0 && (t.storage_offset() < 0 || std::size_t(last + 1) * t.element_size() > t.storage().nbytes()))
        throw std::runtime_error("tensor '" + prefix + name + "' reaches past the end of its data");
      out.tensors[prefix + name] = t.contiguous().clone();
    } else if (v.isObject()) {
      walk(v, states, prefix + name + ".", out, depth + 1);
    } else if (depth == 0 && name.rfind("feudalnav.", 0) == 0) {
      const std::string key = name.substr(std::strlen("feudalnav."));
      if (v.isString()) out.meta[key] = v.toStringRef();
      else if (v.isInt()) out.meta[key] = v.toInt();
    }
  }
}

}  // namespace

WeightFile read_legacy_archive(const std::string& path) {
  auto fault = [&](const std::string& what) { return std::runtime_error("legacy model archive " + path + ": " + what); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw fault("not a regular file");
  if (std::filesystem::file_size(path, ec) > kMaxWeightFileBytes) throw fault("larger than a model file may be");
  WeightFile out;
  try {
    caffe2::serialize::PyTorchStreamReader reader(path);
    if (!reader.hasRecord("data.pkl")) throw fault("it has no data.pkl (not a libtorch archive)");
    auto [pickle, pickle_size] = reader.getRecord("data.pkl");
    if (pickle_size > kMaxPickleBytes) throw fault("its data.pkl is over 4 MiB, more than a FeudalNav model's");
    std::size_t pos = 0;
    auto read_pickle = [&, size = pickle_size](char* buf, std::size_t n) {
      const std::size_t k = std::min(n, size - pos);
      std::memcpy(buf, static_cast<const char*>(pickle.get()) + pos, k);
      pos += k;
      return k;
    };
    // Every class the pickle names becomes an empty class: nothing of code/ is read.
    auto unit = std::make_shared<torch::jit::CompilationUnit>();
    std::map<std::string, c10::ClassTypePtr> classes;
    auto resolve = [&](const c10::QualifiedName& name) {
      auto& c = classes[name.qualifiedName()];
      if (!c) c = c10::ClassType::create(name, unit);
      return c10::StrongTypePtr(unit, c);
    };
    States states;
    auto load_object = [&](const at::StrongTypePtr& type, c10::IValue state) {
      auto object = c10::ivalue::Object::create(type, 0);
      states[object.get()] = std::move(state);
      return object;
    };
    auto read_record = [&](const std::string& key) { return std::get<0>(reader.getRecord("data/" + key)); };
    torch::jit::Unpickler unpickler(read_pickle, resolve, load_object, read_record, c10::Device(c10::kCPU));
    const c10::IValue root = unpickler.parse_ivalue();
    if (!root.isObject()) throw fault("its data.pkl does not hold a module");
    walk(root, states, "", out, 0);
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw fault("it cannot be read (" + torch_error_text(e) + ")");
  }
  if (out.tensors.empty()) throw fault("it holds no tensors");
  out.meta["format"] = "feudalnav-net";
  for (const char* key : {"bins_x", "bins_y", "hidden"})  // absent in archives made before those settings
    if (!out.meta.contains(key)) out.meta[key] = 0;
  return out;
}

}  // namespace fn::nets
