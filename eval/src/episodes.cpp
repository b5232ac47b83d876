#include "feudalnav/eval/episodes.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "feudalnav/actors/sim_assets.hpp"  // fn::actors::episode_list: the simulator's order, by its own code

namespace fn::eval {
namespace fs = std::filesystem;

bool has_episode_files(const std::string& dir) {
  for (const auto& c : sim::all_categories())
    if (fs::exists(sim::category_episode_file(dir, c))) return true;
  return false;
}

void ensure_episode_set(const std::string& dir, const std::string& make) {
  if (has_episode_files(dir)) return;
  if (make.empty())
    throw std::runtime_error("episode directory " + dir + " holds no episode files and the config has no episodes.make "
                             "(make them with `feudalnav gen-episodes --out " + dir + "`)");
  const fs::path lock_path = fs::path(dir).string() + ".lock";
  if (lock_path.has_parent_path()) fs::create_directories(lock_path.parent_path());
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create lock file " + lock_path.string());
  ::flock(fd, LOCK_EX);  // another shard may be making the same set: wait for it
  if (!has_episode_files(dir)) {
    // `feudalnav` in the command is this very binary, wherever it was built.
    char self[PATH_MAX] = {0};
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    std::string path_env = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
    if (n > 0) path_env = fs::path(std::string(self, std::size_t(n))).parent_path().string() + ":" + path_env;
    std::cerr << "bench: making the episode set " << dir << ": " << make << "\n";
    // Its output goes to stderr: stdout carries bench's table.
    const std::string command = "PATH='" + path_env + "'; export PATH; { " + make + "\n} 1>&2";
    const int status = std::system(command.c_str());
    if (status != 0 || !has_episode_files(dir)) {
      ::close(fd);
      throw std::runtime_error("episodes.make failed (" + make + ")" +
                               (status == 0 ? ": it made no episode files in " + dir : std::string()));
    }
  }
  ::close(fd);
}

std::shared_ptr<const std::vector<sim::Episode>> load_episode_set(Resources& resources, const std::string& dir,
                                                                   int per_category) {
  if (!fs::is_directory(dir)) throw std::runtime_error("episode set " + dir + " is not a directory");
  auto list = actors::episode_list(resources, dir);
  std::array<int, 6> count{};
  const std::size_t need = std::size_t(6) * std::size_t(per_category);
  for (std::size_t i = 0; i < std::min(need, list->size()); ++i)
    if ((*list)[i].category) ++count[std::size_t((*list)[i].category->index())];
  for (const auto& c : sim::all_categories())
    if (count[std::size_t(c.index())] < per_category)
      throw std::runtime_error("episode set " + dir + " has " + std::to_string(count[std::size_t(c.index())]) + " " +
                               c.name() + " episodes, fewer than per_category = " + std::to_string(per_category) +
                               " (lower it, or make the set with `feudalnav gen-episodes --per-category " +
                               std::to_string(per_category) + "`)");
  return list;
}

std::string episode_set_digest(const std::vector<sim::Episode>& episodes, int per_category) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, as the graph files' hashes
  auto add = [&](const std::string& text) {
    for (const char c : text) h = (h ^ std::uint8_t(c)) * 1099511628211ull;
    h = (h ^ 0x1fu) * 1099511628211ull;  // a separator: "ab","c" differs from "a","bc"
  };
  auto add_floats = [&](const float* v, int n) {
    char buf[32];
    for (int i = 0; i < n; ++i) {
      std::snprintf(buf, sizeof buf, "%a", double(v[i]));  // exact, and the same text on every machine
      add(buf);
    }
  };
  const std::size_t n = std::min(episodes.size(), std::size_t(6) * std::size_t(std::max(0, per_category)));
  for (std::size_t i = 0; i < n; ++i) {
    const sim::Episode& e = episodes[i];
    add(e.episode_id);
    add(e.scene_id);
    add_floats(e.start_position.data(), 3);
    add_floats(e.start_rotation.data(), 4);
    add_floats(e.goal_position.data(), 3);
    add_floats(e.goal_rotation.data(), 4);
    add_floats(&e.length_shortest, 1);
    add(e.category ? e.category->name() : std::string("-"));
  }
  char out[24];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace fn::eval
