// libFuzzer target: deploy-group and observer names (identity_name_problem in
// framework/include/feudalnav/framework/graph.hpp), which `security init` turns
// into file names and certificate subjects, and which `validate` checks in a
// graph. A name it accepts must be 1-64 letters, digits, '_' or '-', not
// starting with '-', so that DIR/NAME.key stays inside DIR and no shell or
// openssl argument can be made of it; printable() of any name must be plain ASCII.
#include <cstdint>
#include <string>

#include "feudalnav/framework/graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string name(reinterpret_cast<const char*>(data), size);
  if (fn::identity_name_problem(name).empty()) {
    if (name.empty() || name.size() > 64 || name[0] == '-') __builtin_trap();
    for (const char c : name)
      if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
        __builtin_trap();
  }
  for (const char c : fn::printable(name))
    if (c < 0x20 || c > 0x7e) __builtin_trap();
  return 0;
}
