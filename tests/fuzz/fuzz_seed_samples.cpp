// Writes fuzz_sample seeds from a recording: one file per distinct message
// type and size, "<type name>\0<CDR bytes>", the input format fuzz_sample reads.
// Used by make_corpus.sh (a plain program, not a fuzz target).
#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/recorder.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_seed_samples RECORDING OUT_DIR\n";
    return 2;
  }
  fn::register_framework_messages();
  fn::register_nav_messages();
  try {
    std::set<std::pair<std::string, std::size_t>> written;
    for (const fn::RecordedMessage& m : fn::read_recording(argv[1])) {
      const std::vector<std::uint8_t> cdr = fn::to_cdr(*m.type, m.message.get());
      if (!written.insert({m.type->name, cdr.size()}).second) continue;
      std::string file = m.type->name + "-" + std::to_string(cdr.size());
      for (char& c : file) c = c == ':' ? '_' : c;
      std::ofstream out(std::string(argv[2]) + "/" + file, std::ios::binary);
      out.write(m.type->name.c_str(), std::streamsize(m.type->name.size() + 1));  // with its NUL
      out.write(reinterpret_cast<const char*>(cdr.data()), std::streamsize(cdr.size()));
    }
    std::cout << written.size() << " sample seeds from " << argv[1] << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seed_samples: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
