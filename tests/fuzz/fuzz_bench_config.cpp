// libFuzzer target: `feudalnav bench`'s config reader (eval/src/config.cpp)
// on arbitrary YAML text. Every input must end in a config or a GraphError /
// UsageError / runtime_error with a message, never a crash, a hang or
// unbounded memory. Graph entries name files; the seeds name the project's own
// graphs, so run it from the repository root to reach past that check.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "feudalnav/eval/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The reader takes a path: each input goes to this process's own file.
  static const std::string path = "/tmp/fuzz_bench_config_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  try {
    const fn::eval::BenchConfig config = fn::eval::load_bench_config(path);
    if (config.graphs.empty()) __builtin_trap();  // a config that scores nothing must be refused
  } catch (const std::runtime_error&) {
    // A refused config: GraphError (each problem at its line), UsageError or another error with a message.
  }
  return 0;
}
