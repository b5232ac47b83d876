#include "torch_errors.hpp"

#include <c10/util/Exception.h>

namespace fn::nets {

std::string torch_error_text(const std::exception& e, std::size_t limit) {
  const auto* c10_error = dynamic_cast<const c10::Error*>(&e);
  std::string text = c10_error ? c10_error->what_without_backtrace() : e.what();
  // Some errors still carry "Exception raised from ..." lines; the first line says what went wrong.
  if (const auto cut = text.find("\nException raised from"); cut != std::string::npos) text.resize(cut);
  if (text.size() > limit) text = text.substr(0, limit) + "...";
  return text;
}

}  // namespace fn::nets
