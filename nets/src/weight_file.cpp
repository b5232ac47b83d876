#include "weight_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace fn::nets {

namespace {

std::string shape_text(c10::ScalarType type, at::IntArrayRef sizes) {
  std::string s = std::string(type == torch::kFloat32 ? "float32" : type == torch::kInt64 ? "int64" : c10::toString(type)) + " [";
  for (std::size_t i = 0; i < sizes.size(); ++i) s += (i ? ", " : "") + std::to_string(sizes[i]);
  return s + "]";
}

}  // namespace

void write_weight_file(const std::string& path, const nlohmann::json& meta, const NamedTensors& tensors) {
  std::vector<WeightEntry> entries;
  std::vector<torch::Tensor> kept;  // contiguous copies, alive until written
  std::vector<const void*> data;
  for (const auto& [name, tensor] : tensors) {
    const torch::Tensor t = tensor.detach().contiguous().cpu();
    if (t.scalar_type() != torch::kFloat32 && t.scalar_type() != torch::kInt64)
      throw std::invalid_argument(std::string("a weight file holds float32 or int64 tensors, not ") +
                                  c10::toString(t.scalar_type()) + " ('" + name + "')");
    WeightEntry e;
    e.name = name;
    e.is_float = t.scalar_type() == torch::kFloat32;
    e.shape = t.sizes().vec();
    e.bytes = std::size_t(t.numel()) * t.element_size();
    entries.push_back(std::move(e));
    kept.push_back(t);
    data.push_back(t.data_ptr());
  }
  const std::string bytes = write_weight_bytes(meta, std::move(entries), data);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

WeightFile read_weight_file(const std::string& path) {
  auto fault = [&](const std::string& what) { return std::runtime_error("model file " + path + ": " + what); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw fault("not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw fault("cannot be read (" + ec.message() + ")");
  if (size > kMaxWeightFileBytes)  // before reading a byte
    throw fault("is " + std::to_string(size >> 20) + " MiB, more than a model file may be (" +
                std::to_string(kMaxWeightFileBytes >> 20) + " MiB)");
  std::string bytes(std::size_t(size), '\0');
  {
    std::ifstream in(path, std::ios::binary);
    if (!in || !in.read(bytes.data(), std::streamsize(bytes.size()))) throw fault("cannot be read whole");
  }
  WeightHeader header;
  try {
    header = parse_weight_file(bytes);
  } catch (const std::runtime_error& e) {
    throw fault(e.what());
  }
  WeightFile file;
  file.meta = header.meta;
  for (const WeightEntry& e : header.entries) {
    torch::Tensor t = torch::empty(e.shape, torch::TensorOptions().dtype(e.is_float ? torch::kFloat32 : torch::kInt64));
    if (e.bytes) std::memcpy(t.data_ptr(), bytes.data() + header.data_start + e.offset, e.bytes);
    file.tensors.emplace(e.name, std::move(t));
  }
  return file;
}

NamedTensors module_state(const torch::nn::Module& module, const std::string& prefix) {
  NamedTensors out;
  for (const auto& p : module.named_parameters(true)) out.emplace_back(prefix + p.key(), p.value());
  for (const auto& b : module.named_buffers(true)) out.emplace_back(prefix + b.key(), b.value());
  return out;
}

void load_module_state(torch::nn::Module& module, const WeightFile& file, const std::string& prefix,
                       std::vector<std::string>& used) {
  torch::NoGradGuard no_grad;
  for (auto& [name, target] : module_state(module, prefix)) {
    const auto it = file.tensors.find(name);
    if (it == file.tensors.end()) throw std::runtime_error("it has no tensor '" + name + "' (made for another network?)");
    const torch::Tensor& got = it->second;
    if (got.scalar_type() != target.scalar_type() || got.sizes() != target.sizes())
      throw std::runtime_error("tensor '" + name + "' is " + shape_text(got.scalar_type(), got.sizes()) +
                               " in the file, its spec needs " + shape_text(target.scalar_type(), target.sizes()));
    target.copy_(got);
    used.push_back(name);
  }
}

void refuse_unused(const WeightFile& file, const std::vector<std::string>& used) {
  const std::set<std::string> known(used.begin(), used.end());
  for (const auto& [name, t] : file.tensors)
    if (!known.count(name)) throw std::runtime_error("it holds tensor '" + name + "', which its network does not have");
}

}  // namespace fn::nets
