#include "feudalnav/framework/diagnostic.hpp"

#include <cstdio>

namespace fn {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? "<graph>" : file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

namespace {

/// `text` with control characters and the invisible Unicode format characters
/// (bidirectional overrides and isolates, zero-width spaces and joiners, the
/// byte-order mark) written as \xNN escapes: a graph's names and values reach
/// messages, and these would reorder or hide what the terminal shows, or forge
/// a line of output. Other UTF-8 (a file name with accents) stays as it is.
std::string shown(const std::string& text) {
  std::string out;
  auto escape = [&out](const std::string& bytes) {
    for (const unsigned char c : bytes) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const unsigned char c1 = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    const unsigned char c2 = i + 2 < text.size() ? static_cast<unsigned char>(text[i + 2]) : 0;
    const bool format = (c == 0xe2 && c1 == 0x80 && ((c2 >= 0x8b && c2 <= 0x8f) || (c2 >= 0xaa && c2 <= 0xae))) ||
                        (c == 0xe2 && c1 == 0x81 && c2 >= 0xa6 && c2 <= 0xa9) || (c == 0xef && c1 == 0xbb && c2 == 0xbf);
    if (format) {
      escape(text.substr(i, 3));
      i += 2;
    } else if (c == 0xd8 && c1 == 0x9c) {  // U+061C, the Arabic letter mark
      escape(text.substr(i, 2));
      ++i;
    } else if (c < 0x20 || c == 0x7f) {
      escape(std::string(1, char(c)));
    } else {
      out += char(c);
    }
  }
  return out;
}

}  // namespace

std::string Diagnostic::str() const {
  std::string s = shown(where.str()) + ": error: " + shown(message);
  if (!fix.empty()) s += " (fix: " + shown(fix) + ")";
  return s;
}

static std::string join(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += (s.empty() ? "" : "\n") + d.str();
  return s;
}

GraphError::GraphError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace fn
