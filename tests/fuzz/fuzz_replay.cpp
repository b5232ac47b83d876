// libFuzzer target: the recording reader that replay loads (MCAP, and the older
// FNREC1), indexing included.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/replay.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fn::register_framework_messages();
  fn::register_nav_messages();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fn::fuzz::write_scratch("recording.mcap", data, size);
  try {
    (void)fn::ReplayIndex::load(path);
  } catch (const std::runtime_error&) {
    // Refused with a message naming the file and the offset. Expected.
  }
  return 0;
}
