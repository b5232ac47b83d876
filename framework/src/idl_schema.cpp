#include "feudalnav/framework/idl_schema.hpp"

#include <map>
#include <mutex>
#include <sstream>

extern const char feudalnav_framework_idl_text[];  // generated from idl/framework.idl

namespace fn {
namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::string>& registry() {
  static std::map<std::string, std::string> files;
  return files;
}

std::string without_includes(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("#include", 0) != 0) out += line + "\n";
  return out;
}
}  // namespace

bool register_idl_text(const std::string& file_name, const char* text) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[file_name] = without_includes(text);
  return true;
}

std::string idl_schema_text() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::string all = without_includes(feudalnav_framework_idl_text);
  for (const auto& [name, text] : registry())
    if (name != "framework.idl") all += "\n" + text;
  return all;
}

}  // namespace fn
