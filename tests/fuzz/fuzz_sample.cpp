// libFuzzer target: the validation every DDS sample and every recorded message
// goes through (from_cdr: Cyclone's normaliser, then the type's validator), for
// every message type of the framework and of the navigation actors. An input is
// a type name ("fn::Image"), a NUL, and the sample's CDR bytes. A sample that
// passes must also serialise and summarise without fault.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/messages.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fn::register_framework_messages();
  fn::register_nav_messages();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const void* nul = std::memchr(data, 0, size);
  if (!nul) return 0;
  const std::size_t name_size = static_cast<const std::uint8_t*>(nul) - data;
  const fn::MessageType* type = fn::find_message_type(std::string(reinterpret_cast<const char*>(data), name_size));
  if (!type) return 0;
  try {
    std::shared_ptr<void> sample = fn::from_cdr(*type, data + name_size + 1, size - name_size - 1);
    (void)type->summary(sample.get());
    (void)fn::to_cdr(*type, sample.get());
    int w, h, c, encoding;
    const std::uint8_t* pixels;
    if (type->as_image(sample.get(), w, h, c, encoding, pixels)) {
      // A valid image's buffer holds w * h * c bytes; touch the last one so ASan
      // sees a validator that let a short buffer through.
      if (w > 0 && h > 0 && c > 0) {
        volatile std::uint8_t last = pixels[std::size_t(w) * h * c * (encoding == 0 ? 1 : 4) - 1];
        (void)last;
      }
    }
  } catch (const std::runtime_error&) {
    // Refused: truncated, lengths outside the buffer, or invalid contents. Expected.
  }
  return 0;
}
