// `feudalnav`: one binary, one subcommand per file (see command.hpp).
#include <algorithm>
#include <iostream>

#include "cli/command.hpp"

namespace fn::tools {

std::map<std::string, Command>& commands() {
  static std::map<std::string, Command> all;
  return all;
}

RegisterCommand::RegisterCommand(std::string name, std::string summary,
                                 std::function<int(const std::vector<std::string>&)> run) {
  commands()[name] = Command{name, std::move(summary), std::move(run)};
}

}  // namespace fn::tools

static void print_help(std::ostream& out) {
  out << "usage: feudalnav COMMAND [options]   (feudalnav COMMAND --help for details)\n\ncommands:\n";
  std::size_t width = 0;
  for (const auto& [name, c] : fn::tools::commands()) width = std::max(width, name.size());
  for (const auto& [name, c] : fn::tools::commands())
    out << "  " << name << std::string(width + 2 - name.size(), ' ') << c.summary << "\n";
}

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    print_help(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  auto& all = fn::tools::commands();
  auto it = all.find(argv[1]);
  if (it == all.end()) {
    std::cerr << "feudalnav: unknown command '" << argv[1] << "'\n";
    print_help(std::cerr);
    return 2;
  }
  return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
}
