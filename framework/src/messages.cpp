#include "feudalnav/framework/messages.hpp"

#include <cstdio>
#include <limits>

namespace fn {

std::string validate_image(const void* sample) {
  const auto* m = static_cast<const fn_Image*>(sample);
  const std::size_t value_size = image_value_size(m->encoding);
  if (value_size == 0) return "unknown image encoding " + std::to_string(m->encoding);
  if (m->width == 0 || m->height == 0 || m->channels == 0) {
    if (m->data._length == 0) return "";  // an empty image is legal
    return "image with a zero dimension carries " + std::to_string(m->data._length) + " bytes";
  }
  if (m->width > 16384 || m->height > 16384 || m->channels > 64)
    return "image dimensions " + std::to_string(m->width) + "x" + std::to_string(m->height) + "x" +
           std::to_string(m->channels) + " exceed the limit 16384x16384x64";
  const std::uint64_t expected = std::uint64_t(m->width) * m->height * m->channels * value_size;
  if (expected != m->data._length)
    return "image declares " + std::to_string(m->width) + "x" + std::to_string(m->height) + "x" +
           std::to_string(m->channels) + " (" + std::to_string(expected) + " bytes) but carries " +
           std::to_string(m->data._length) + " bytes";
  if (m->data._length > 0 && m->data._buffer == nullptr) return "image data buffer is null";
  return "";
}

std::string summarize_image(const void* sample) {
  const auto* m = static_cast<const fn_Image*>(sample);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%ux%ux%u %s", m->width, m->height, m->channels, m->encoding == 0 ? "u8" : "f32");
  return buf;
}

bool image_view(const void* sample, int& w, int& h, int& c, int& encoding, const std::uint8_t*& data) {
  const auto* m = static_cast<const fn_Image*>(sample);
  w = int(m->width), h = int(m->height), c = int(m->channels), encoding = m->encoding;
  data = m->data._buffer;
  return true;
}

std::string summarize_scalar(const void* sample) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<const fn_Scalar*>(sample)->value);
  return buf;
}

std::string summarize_bytes(const void* sample) {
  const auto* m = static_cast<const fn_Bytes*>(sample);
  return std::to_string(m->data._length) + " bytes";
}

std::string validate_actor_done(const void* sample) {
  const auto* m = static_cast<const fn_ActorDone*>(sample);
  if (!m->actor || !m->actor[0]) return "control message without an actor name";
  return "";
}

std::shared_ptr<fn_Image> make_image(std::uint32_t width, std::uint32_t height, std::uint32_t channels,
                                     std::uint8_t encoding) {
  auto img = make_message<fn_Image>();
  img->width = width, img->height = height, img->channels = channels, img->encoding = encoding;
  resize_sequence(img->data, std::size_t(width) * height * channels * image_value_size(encoding));
  return img;
}

void register_framework_messages() {
  message_type<fn_Scalar>();
  message_type<fn_Bytes>();
  message_type<fn_Image>();
  message_type<fn_ActorDone>();
}

}  // namespace fn
