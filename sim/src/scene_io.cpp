// Scene-spec resolution: generated houses (cached) and files by extension.
#include "feudalnav/sim/scene_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/occupancy_map.hpp"

namespace fn::sim {

namespace {

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::shared_ptr<const Scene> generated(const std::string& spec) {
  // Houses are deterministic and a few MB each: keep the ones asked for, so
  // K parallel episodes on one house share one Scene (and its BVH upstream).
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const Scene>> cache;
  {
    std::lock_guard<std::mutex> lock(mu);
    if (auto it = cache.find(spec); it != cache.end()) return it->second;
  }
  const std::string body = spec.substr(4);
  const auto slash = body.find('/');
  if (slash == std::string::npos || slash + 1 >= body.size())
    throw std::runtime_error("scene spec '" + spec + "': expected gen:<split>/<index> or gen:seed/<n>");
  const std::string split = body.substr(0, slash), num = body.substr(slash + 1);
  // Any 64-bit seed is a house (gen:seed/<n>); a split's index is small. 20 digits may still exceed 2^64.
  const bool digits = std::all_of(num.begin(), num.end(), [](unsigned char c) { return std::isdigit(c); });
  if (!digits || num.size() > 20 || (num.size() == 20 && num > "18446744073709551615"))
    throw std::runtime_error("scene spec '" + spec + "': '" + num.substr(0, 24) + "' is not a house index" +
                             (split == "seed" ? " (a seed is 0 .. 18446744073709551615)" : ""));
  const auto n = std::stoull(num);
  std::uint64_t seed;
  try {
    seed = split == "seed" ? n : split_seed(split, static_cast<int>(std::min<unsigned long long>(n, 1u << 30)));
  } catch (const std::exception& e) {
    throw std::runtime_error("scene spec '" + spec + "': " + e.what());
  }
  HouseConfig config;
  config.plain = split != "seed" && split_is_plain(split);
  auto scene = std::make_shared<Scene>(generate_house(seed, config));
  scene->name = split == "seed" ? "seed_" + num : split + "_" + num;
  std::lock_guard<std::mutex> lock(mu);
  return cache.emplace(spec, std::move(scene)).first->second;
}

}  // namespace

std::shared_ptr<const Scene> load_scene(const std::string& spec) {
  if (spec.rfind("gen:", 0) == 0) return generated(spec);
  if (spec.empty()) throw std::runtime_error("empty scene spec");
  if (!std::filesystem::exists(spec)) throw std::runtime_error(spec + ": no such file");
  const std::string ext = lower_ext(spec);
  if (ext == ".yaml" || ext == ".yml") return std::make_shared<Scene>(load_occupancy_map_scene(spec));
  return std::make_shared<Scene>(load_mesh_file(spec));
}

std::vector<std::string> list_scene_specs(const std::string& split) { return split_scene_specs(split); }

}  // namespace fn::sim
