// libtorch's errors as one readable line. Its exceptions carry a C++ backtrace
// of thirty frames that names none of the project's files; users need the
// first line. Private to nets/src.
#pragma once

#include <cstddef>
#include <exception>
#include <string>

namespace fn::nets {

/// The error's text without libtorch's backtrace, at most `limit` characters.
std::string torch_error_text(const std::exception& e, std::size_t limit = 200);

}  // namespace fn::nets
