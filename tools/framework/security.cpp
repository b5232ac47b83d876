// `feudalnav security init DIR --graph GRAPH`: what a small secure deployment
// needs (a CA, a certificate and key per deploy group, signed governance and
// permissions), for `run --security DIR` or the graph's `security:`.
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/framework/dds_security.hpp"

namespace fn::tools {
namespace {

int run_security(const std::vector<std::string>& argv) {
  std::string action, graph_file, protection = "encrypt";
  SecurityInit init;
  std::vector<std::string> observers;
  auto app = cli::make_app(
      "security",
      "init DIR --graph GRAPH: makes a DDS Security directory for a deployed graph with openssl: a CA\n"
      "(ca.pem, ca.key), a certificate and key per deploy group, governance.p7s (no participant without\n"
      "a certificate; discovery, liveliness and data protected) and per group a signed permissions\n"
      "document granting only its own channels. Start each group with `run GRAPH --group G --security\n"
      "DIR` (or `security: DIR` in the graph). Keep ca.key off the hosts; copy each host its own key.");
  app->add_option("ACTION", action, "init")->required();
  app->add_option("DIR", init.dir, "directory to create (new, or empty)")->required();
  // Checked in the body, so that an unknown option is the error reported first.
  app->add_option("--graph", graph_file, "the deployed graph (its deploy groups and channels); required");
  app->add_option("--observer", observers,
                  "an extra identity that may tap the run (`tap --as`) but read or write no channel (repeatable)");
  app->add_option("--protection", protection, "data protection: encrypt (default), sign or none");
  cli::integer(*app, "--days", init.days, "validity of certificates and permissions in days (default 365)");
  return cli::run("security", *app, argv, [&] {
    if (action != "init") throw UsageError("unknown action '" + action + "' (the action is: init)");
    if (graph_file.empty()) throw UsageError("--graph is required: the deployed graph");
    try {
      init.protection = parse_data_protection(protection);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (init.days < 1 || init.days > kMaxDays)
      throw UsageError("--days must be from 1 to " + std::to_string(kMaxDays) + " (100 years)");
    if (init.dir.empty()) throw UsageError("DIR is empty: name a new or empty directory for the deployment's files");
    init.observers = observers;
    GraphSpec g;
    try {  // the file's own errors, in the usual form; actor types need not be built here
      g = load_graph_file(graph_file);
    } catch (const GraphError& e) {
      std::cerr << e.what() << "\n";
      return 1;
    }
    make_security_dir(g, init);
    std::cout << "DDS Security for " << graph_file << " in " << init.dir << " (data: " << protection << ")\n";
    for (const auto& group : g.groups()) std::cout << "  group " << group << ": " << group << ".pem, " << group << ".key\n";
    for (const auto& o : observers) std::cout << "  observer " << o << ": " << o << ".pem, " << o << ".key\n";
    std::cout << "start each group with: feudalnav run " << graph_file << " --group G --security " << init.dir << "\n";
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("security", "make DDS Security files for a deployment (security init)", run_security);

}  // namespace fn::tools
