// The caches' writer (cache_file.hpp): a private temporary file a writer, and
// the cleanup of those whose writer was killed.
#include "cache_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fn::learning {
namespace {

namespace fs = std::filesystem;

/// Removes FILE.tmp.PID.N beside `file` whose process PID no longer exists. A
/// live PID's file may be another training's write in progress: it stays.
void remove_dead_writers_files(const fs::path& file) {
  const std::string prefix = file.filename().string() + ".tmp.";
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // PID.N
    const auto dot = rest.find('.');
    if (dot == 0 || dot == std::string::npos || rest.find_first_not_of("0123456789.") != std::string::npos) continue;
    const long pid = std::stol(rest.substr(0, dot));
    if (pid <= 0 || pid == long(::getpid())) continue;  // this process's own are its threads' writes
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace

std::string private_tmp_name(const std::string& file) {
  static std::atomic<unsigned> counter{0};
  return file + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

void write_cache_file(const std::string& file, const std::function<void(std::ostream&)>& fill) {
  remove_dead_writers_files(file);
  const std::string tmp = private_tmp_name(file);
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::binary);
    if (out) {
      fill(out);
      out.flush();
      written = bool(out);
    }
  }
  if (!written) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(tmp + ": cannot write the cache " + file + " (disk full, or no write permission?)");
  }
  fs::rename(tmp, file);
}

}  // namespace fn::learning
