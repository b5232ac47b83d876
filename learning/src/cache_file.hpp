// Caches that several processes may build at once (two trainings on one
// demonstration set): each writer fills a temporary file of its own and renames
// it over the cache, so a reader sees a whole cache or none, and two writers of
// the same cache never rename each other's half-written file.
#pragma once

#include <unistd.h>

#include <atomic>
#include <string>

namespace fn::learning {

/// A temporary name beside `file` that no other process or thread uses:
/// FILE.tmp.PID.N.
inline std::string private_tmp_name(const std::string& file) {
  static std::atomic<unsigned> counter{0};
  return file + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace fn::learning
