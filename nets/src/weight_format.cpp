#include "weight_format.hpp"

#include <algorithm>
#include <cstring>
#include <set>
#include <stdexcept>

namespace fn::nets {
namespace {

constexpr char kMagic[8] = {'F', 'N', 'W', 'E', 'I', 'G', 'H', 'T'};
constexpr std::uint32_t kVersion = 1;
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

/// One entry of the header's "tensors" list, every field checked against the data's size.
WeightEntry parse_entry(const nlohmann::json& t, std::size_t index, std::size_t data_bytes) {
  const std::string where = "tensor " + std::to_string(index) + " of its header";
  if (!t.is_object()) throw std::runtime_error(where + " is not an object");
  for (const char* key : {"name", "dtype", "shape", "offset", "bytes"})
    if (!t.contains(key)) throw std::runtime_error(where + " has no '" + key + "'");
  if (!t["name"].is_string()) throw std::runtime_error(where + ": 'name' is not a string");
  WeightEntry e;
  e.name = t["name"].get<std::string>();
  if (e.name.empty() || e.name.size() > 256) throw std::runtime_error(where + ": its name is empty or over 256 characters");
  for (const char c : e.name)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
      throw std::runtime_error(where + ": its name holds a character that is not printable ASCII");
  const std::string named = "tensor '" + e.name + "'";
  if (!t["dtype"].is_string() || (t["dtype"] != "f32" && t["dtype"] != "i64"))
    throw std::runtime_error(named + ": dtype must be \"f32\" or \"i64\"");
  e.is_float = t["dtype"] == "f32";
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
  const std::size_t element = e.is_float ? 4 : 8;
  if (e.bytes != count * element)
    throw std::runtime_error(named + ": its shape needs " + std::to_string(count * element) + " bytes, its header says " +
                             std::to_string(e.bytes));
  if (e.bytes > data_bytes - e.offset)
    throw std::runtime_error(named + " reaches past the end of the file (cut short?): bytes " + std::to_string(e.offset) +
                             "-" + std::to_string(e.offset + e.bytes) + " of " + std::to_string(data_bytes));
  return e;
}

}  // namespace

bool is_weight_file(const std::string& bytes) {
  return bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0;
}

WeightHeader parse_weight_file(const std::string& bytes) {
  if (bytes.size() > kMaxWeightFileBytes)
    throw std::runtime_error("is " + std::to_string(bytes.size() >> 20) + " MiB, more than a model file may be (" +
                             std::to_string(kMaxWeightFileBytes >> 20) + " MiB)");
  if (bytes.size() < kWeightPrefixBytes || !is_weight_file(bytes)) {
    const bool zip = bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == 'K';
    throw std::runtime_error(zip ? "is a libtorch archive, a format FeudalNav no longer reads (it can carry code); "
                                   "convert it once with `feudalnav convert-model FILE`"
                                 : "is not a FeudalNav weight file (no FNWEIGHT magic)");
  }
  if (const std::uint32_t v = get_u32(bytes.data() + 8); v != kVersion)
    throw std::runtime_error("has format version " + std::to_string(v) + "; this build reads version " +
                             std::to_string(kVersion));
  const std::size_t header_bytes = get_u32(bytes.data() + 12);
  if (header_bytes > kMaxHeaderBytes || header_bytes > bytes.size() - kWeightPrefixBytes)
    throw std::runtime_error("declares a " + std::to_string(header_bytes) + "-byte header, beyond the file or over 1 MiB");
  const std::string header = bytes.substr(kWeightPrefixBytes, header_bytes);
  if (nesting_depth(header) > kMaxHeaderDepth)
    throw std::runtime_error("its header nests deeper than " + std::to_string(kMaxHeaderDepth));
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(header);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("its header is not JSON (") + e.what() + ")");
  }
  if (!h.is_object() || !h.contains("meta") || !h["meta"].is_object() || !h.contains("tensors") || !h["tensors"].is_array())
    throw std::runtime_error("its header must be an object with \"meta\" (an object) and \"tensors\" (a list)");
  if (h["tensors"].size() > kMaxTensors)
    throw std::runtime_error("its header lists more than " + std::to_string(kMaxTensors) + " tensors");
  WeightHeader out;
  out.meta = h["meta"];
  out.data_start = kWeightPrefixBytes + header_bytes;
  const std::size_t data_bytes = bytes.size() - out.data_start;
  std::set<std::string> names;
  for (std::size_t i = 0; i < h["tensors"].size(); ++i) {
    out.entries.push_back(parse_entry(h["tensors"][i], i, data_bytes));
    if (!names.insert(out.entries.back().name).second)
      throw std::runtime_error("tensor '" + out.entries.back().name + "' is listed twice");
  }
  return out;
}

std::string write_weight_bytes(const nlohmann::json& meta, std::vector<WeightEntry> entries,
                               const std::vector<const void*>& data) {
  nlohmann::json list = nlohmann::json::array();
  std::size_t offset = 0;
  for (WeightEntry& e : entries) {
    e.offset = offset;
    list.push_back({{"name", e.name}, {"dtype", e.is_float ? "f32" : "i64"}, {"shape", e.shape}, {"offset", e.offset},
                    {"bytes", e.bytes}});
    offset += (e.bytes + kAlign - 1) / kAlign * kAlign;
  }
  const std::string header = nlohmann::json{{"meta", meta}, {"tensors", list}}.dump();
  if (header.size() > kMaxHeaderBytes) throw std::invalid_argument("a weight file's header is over 1 MiB");
  std::string out(kMagic, sizeof kMagic);
  put_u32(out, kVersion);
  put_u32(out, std::uint32_t(header.size()));
  out += header;
  const std::size_t data_start = out.size();
  out.resize(data_start + offset, '\0');
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].bytes) std::memcpy(out.data() + data_start + entries[i].offset, data[i], entries[i].bytes);
  return out;
}

}  // namespace fn::nets
