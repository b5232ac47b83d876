// libFuzzer target: a LAVN trajectory's worker_graph.json (learning/src/lavn.cpp),
// which `train`, `cluster` and `eval-waynet` read from datasets a user brings. An
// input is the file's bytes, written into a fresh trajectory directory with one
// frame's images beside it; a refusal is a std::runtime_error naming the file.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "feudalnav/learning/lavn.hpp"

namespace {
const std::string& trajectory_dir() {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path() / ("fuzz_trajectory_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // Frame 1's images, so that inputs naming them get past the file checks.
    std::ofstream(d + "/rgb_00001.jpg") << "not a jpeg";
    std::ofstream(d + "/depth_00001.png") << "not a png";
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& dir = trajectory_dir();
  std::ofstream(dir + "/worker_graph.json", std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  try {
    const fn::learning::LavnTrajectory t = fn::learning::read_trajectory(dir);
    // What it accepts is what its readers index: landmarks on frames it has.
    for (const auto& l : t.landmarks) {
      bool found = false;
      for (const auto& f : t.frames) found |= f.id == l.frame;
      if (!found) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
    // Refused with a message. Expected.
  }
  return 0;
}
