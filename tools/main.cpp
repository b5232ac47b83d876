// `feudalnav`: one binary, one subcommand per file (see command.hpp).
#include <iostream>

#include "command.hpp"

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

static void print_help() {
  std::cout << "usage: feudalnav COMMAND [options]   (feudalnav COMMAND --help for details)\n\ncommands:\n";
  for (const auto& [name, c] : fn::tools::commands()) std::cout << "  " << name << std::string(name.size() < 14 ? 14 - name.size() : 1, ' ') << c.summary << "\n";
}

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    print_help();
    return argc < 2 ? 2 : 0;
  }
  auto& all = fn::tools::commands();
  auto it = all.find(argv[1]);
  if (it == all.end()) {
    std::cerr << "feudalnav: unknown command '" << argv[1] << "'\n";
    print_help();
    return 2;
  }
  return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
}
