#include "feudalnav/sim/limits.hpp"

#include <filesystem>
#include <stdexcept>

namespace fn::sim {

void check_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw std::runtime_error(path + ": cannot open " + what + " (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw std::runtime_error(path + ": not a regular file (a " + what + " is read from a file, not a device, pipe or directory)");
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot read the size of this " + what);
  if (size > max_bytes)
    throw std::runtime_error(path + ": " + std::to_string(size >> 20) + " MiB is larger than a " + what + " may be (" +
                             std::to_string(max_bytes >> 20) + " MiB)");
}

bool is_regular_file_within(const std::string& path, std::uint64_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || ec) return false;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  return !ec && size <= max_bytes;
}

}  // namespace fn::sim
