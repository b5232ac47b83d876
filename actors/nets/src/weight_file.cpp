#include "weight_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

namespace fn::nets {

namespace {

constexpr char kMagic[8] = {'F', 'N', 'W', 'E', 'I', 'G', 'H', 'T'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kPrefixBytes = 16;  // magic, version, header length
constexpr std::size_t kAlign = 64;
constexpr int kMaxDims = 8;
constexpr std::size_t kMaxTensors = 4096;
constexpr int kMaxHeaderDepth = 8;

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += char((v >> (8 * i)) & 0xff);
}
std::uint32_t get_u32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

const char* dtype_name(c10::ScalarType t) {
  if (t == torch::kFloat32) return "f32";
  if (t == torch::kInt64) return "i64";
  throw std::invalid_argument(std::string("a weight file holds float32 or int64 tensors, not ") + c10::toString(t));
}

/// How deep the header's arrays and objects nest (strings skipped): bounded
/// before the JSON parser sees it.
int nesting_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

struct Entry {
  std::string name;
  c10::ScalarType type;
  std::vector<std::int64_t> shape;
  std::size_t offset, bytes;
};

/// One entry of the header's "tensors" list, every field checked against the data's size.
Entry parse_entry(const nlohmann::json& t, std::size_t index, std::size_t data_bytes) {
  const std::string where = "tensor " + std::to_string(index) + " of its header";
  if (!t.is_object()) throw std::runtime_error(where + " is not an object");
  for (const char* key : {"name", "dtype", "shape", "offset", "bytes"})
    if (!t.contains(key)) throw std::runtime_error(where + " has no '" + key + "'");
  if (!t["name"].is_string()) throw std::runtime_error(where + ": 'name' is not a string");
  Entry e;
  e.name = t["name"].get<std::string>();
  if (e.name.empty() || e.name.size() > 256) throw std::runtime_error(where + ": its name is empty or over 256 characters");
  for (const char c : e.name)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
      throw std::runtime_error(where + ": its name holds a character that is not printable ASCII");
  const std::string named = "tensor '" + e.name + "'";
  if (!t["dtype"].is_string() || (t["dtype"] != "f32" && t["dtype"] != "i64"))
    throw std::runtime_error(named + ": dtype must be \"f32\" or \"i64\"");
  e.type = t["dtype"] == "f32" ? torch::kFloat32 : torch::kInt64;
  const nlohmann::json& shape = t["shape"];
  if (!shape.is_array() || shape.size() > std::size_t(kMaxDims))
    throw std::runtime_error(named + ": shape must be a list of at most " + std::to_string(kMaxDims) + " sizes");
  std::size_t count = 1;
  const std::size_t most = data_bytes / 4 + 1;  // no shape may count more elements than the data could hold
  for (const auto& d : shape) {
    if (!d.is_number_unsigned() || d.get<std::uint64_t>() > most)
      throw std::runtime_error(named + ": a size in its shape is not a whole number within the file's data");
    e.shape.push_back(std::int64_t(d.get<std::uint64_t>()));
    count *= std::size_t(e.shape.back());
    if (count > most) throw std::runtime_error(named + ": its shape holds more elements than the file has data");
  }
  for (const char* key : {"offset", "bytes"})
    if (!t[key].is_number_unsigned() || t[key].get<std::uint64_t>() > data_bytes)
      throw std::runtime_error(named + ": '" + key + "' is not a whole number within the file's " +
                               std::to_string(data_bytes) + " bytes of data");
  e.offset = std::size_t(t["offset"].get<std::uint64_t>());
  e.bytes = std::size_t(t["bytes"].get<std::uint64_t>());
  const std::size_t element = e.type == torch::kFloat32 ? 4 : 8;
  if (e.bytes != count * element)
    throw std::runtime_error(named + ": its shape needs " + std::to_string(count * element) + " bytes, its header says " +
                             std::to_string(e.bytes));
  if (e.bytes > data_bytes - e.offset)
    throw std::runtime_error(named + " reaches past the end of the file (cut short?): bytes " + std::to_string(e.offset) +
                             "-" + std::to_string(e.offset + e.bytes) + " of " + std::to_string(data_bytes));
  return e;
}

std::string shape_text(c10::ScalarType type, at::IntArrayRef sizes) {
  std::string s = std::string(type == torch::kFloat32 ? "float32" : type == torch::kInt64 ? "int64" : c10::toString(type)) + " [";
  for (std::size_t i = 0; i < sizes.size(); ++i) s += (i ? ", " : "") + std::to_string(sizes[i]);
  return s + "]";
}

}  // namespace

bool is_weight_file(const std::string& bytes) {
  return bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0;
}

void write_weight_file(const std::string& path, const nlohmann::json& meta, const NamedTensors& tensors) {
  nlohmann::json list = nlohmann::json::array();
  std::vector<torch::Tensor> data;
  std::size_t offset = 0;
  for (const auto& [name, tensor] : tensors) {
    const torch::Tensor t = tensor.detach().contiguous().cpu();
    const std::size_t bytes = std::size_t(t.numel()) * t.element_size();
    list.push_back({{"name", name}, {"dtype", dtype_name(t.scalar_type())}, {"shape", t.sizes().vec()},
                    {"offset", offset}, {"bytes", bytes}});
    data.push_back(t);
    offset += (bytes + kAlign - 1) / kAlign * kAlign;
  }
  const std::string header = nlohmann::json{{"meta", meta}, {"tensors", list}}.dump();
  if (header.size() > kMaxHeaderBytes) throw std::invalid_argument("a weight file's header is over 1 MiB");
  std::string out(kMagic, sizeof kMagic);
  put_u32(out, kVersion);
  put_u32(out, std::uint32_t(header.size()));
  out += header;
  const std::size_t data_start = out.size();
  out.resize(data_start + offset, '\0');
  std::size_t at = 0;
  for (const torch::Tensor& t : data) {
    const std::size_t bytes = std::size_t(t.numel()) * t.element_size();
    if (bytes) std::memcpy(out.data() + data_start + at, t.data_ptr(), bytes);
    at += (bytes + kAlign - 1) / kAlign * kAlign;
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(out.data(), std::streamsize(out.size()));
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
  if (size > kMaxWeightFileBytes)
    throw fault("is " + std::to_string(size >> 20) + " MiB, more than a model file may be (" +
                std::to_string(kMaxWeightFileBytes >> 20) + " MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fault("cannot be opened");
  char prefix[kPrefixBytes];
  if (size < kPrefixBytes || !in.read(prefix, kPrefixBytes) || std::memcmp(prefix, kMagic, sizeof kMagic) != 0) {
    const bool zip = size >= 2 && prefix[0] == 'P' && prefix[1] == 'K';
    throw fault(zip ? "is a libtorch archive, a format FeudalNav no longer reads (it can carry code); convert it once "
                      "with `feudalnav convert-model FILE`"
                    : "is not a FeudalNav weight file (no FNWEIGHT magic)");
  }
  if (const std::uint32_t v = get_u32(prefix + 8); v != kVersion)
    throw fault("has format version " + std::to_string(v) + "; this build reads version " + std::to_string(kVersion));
  const std::size_t header_bytes = get_u32(prefix + 12);
  if (header_bytes > kMaxHeaderBytes || header_bytes > size - kPrefixBytes)
    throw fault("declares a " + std::to_string(header_bytes) + "-byte header, beyond the file or over 1 MiB");
  std::string header(header_bytes, '\0');
  if (!in.read(header.data(), std::streamsize(header_bytes))) throw fault("is cut short inside its header");
  if (nesting_depth(header) > kMaxHeaderDepth) throw fault("its header nests deeper than " + std::to_string(kMaxHeaderDepth));
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(header);
  } catch (const nlohmann::json::exception& e) {
    throw fault(std::string("its header is not JSON (") + e.what() + ")");
  }
  if (!h.is_object() || !h.contains("meta") || !h["meta"].is_object() || !h.contains("tensors") || !h["tensors"].is_array())
    throw fault("its header must be an object with \"meta\" (an object) and \"tensors\" (a list)");
  if (h["tensors"].size() > kMaxTensors) throw fault("its header lists more than " + std::to_string(kMaxTensors) + " tensors");
  const std::size_t data_bytes = std::size_t(size) - kPrefixBytes - header_bytes;
  std::vector<Entry> entries;
  std::set<std::string> names;
  try {
    for (std::size_t i = 0; i < h["tensors"].size(); ++i) {
      entries.push_back(parse_entry(h["tensors"][i], i, data_bytes));
      if (!names.insert(entries.back().name).second)
        throw std::runtime_error("tensor '" + entries.back().name + "' is listed twice");
    }
  } catch (const std::runtime_error& e) {
    throw fault(e.what());
  }
  std::string data(data_bytes, '\0');  // bounded by the file's size, checked above
  if (!in.read(data.data(), std::streamsize(data_bytes))) throw fault("cannot be read whole (it changed while read?)");
  WeightFile file;
  file.meta = h["meta"];
  for (const Entry& e : entries) {
    torch::Tensor t = torch::empty(e.shape, torch::TensorOptions().dtype(e.type));
    if (e.bytes) std::memcpy(t.data_ptr(), data.data() + e.offset, e.bytes);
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
