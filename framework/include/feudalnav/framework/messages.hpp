// The framework's own message types (framework/idl/framework.idl), registered.
#pragma once

#include "feudalnav/framework/message.hpp"

namespace fn {

/// Validators and summaries of the framework's message types.
std::string validate_image(const void* sample);
std::string summarize_image(const void* sample);
bool image_view(const void* sample, int& w, int& h, int& c, int& encoding, const std::uint8_t*& data);
std::string summarize_scalar(const void* sample);
std::string summarize_bytes(const void* sample);
std::string validate_actor_done(const void* sample);

/// Bytes per value of an Image encoding (1 or 4), 0 for an unknown encoding.
inline std::size_t image_value_size(std::uint8_t encoding) { return encoding == 0 ? 1 : encoding == 1 ? 4 : 0; }

/// An Image's values, row after row (`width * height * channels` of them, each
/// image_value_size(encoding) bytes), so that actor code never reaches into the
/// generated sequence fields. `depth_values` reads them as float (encoding 1).
inline std::uint8_t* pixels(fn_Image& img) { return img.data._buffer; }
inline const std::uint8_t* pixels(const fn_Image& img) { return img.data._buffer; }
inline float* depth_values(fn_Image& img) { return reinterpret_cast<float*>(img.data._buffer); }
inline const float* depth_values(const fn_Image& img) { return reinterpret_cast<const float*>(img.data._buffer); }

/// Allocates an Image with zeroed pixels of the given shape.
std::shared_ptr<fn_Image> make_image(std::uint32_t width, std::uint32_t height, std::uint32_t channels,
                                     std::uint8_t encoding);

/// Registers the framework's message types by name (idempotent); called by the
/// registry so that graphs can name them before any actor uses them.
void register_framework_messages();

}  // namespace fn

FEUDALNAV_MESSAGE(fn_Scalar, fn::detail::always_valid, fn::summarize_scalar, fn::detail::not_an_image)
FEUDALNAV_MESSAGE(fn_Bytes, fn::detail::always_valid, fn::summarize_bytes, fn::detail::not_an_image)
FEUDALNAV_MESSAGE(fn_Image, fn::validate_image, fn::summarize_image, fn::image_view)
FEUDALNAV_MESSAGE(fn_ActorDone, fn::validate_actor_done, fn::detail::no_summary, fn::detail::not_an_image)
