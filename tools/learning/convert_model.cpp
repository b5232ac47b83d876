// `feudalnav convert-model FILE...`: rewrites model files made in the
// libtorch archive format FeudalNav used before its weight files (which can
// carry code that libtorch parses on load) as weight files, in place or to
// --out. No archive code is read; the result is checked as every load is.
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/nets/net.hpp"

namespace fn::tools {
namespace {

int run_convert_model(const std::vector<std::string>& argv) {
  std::vector<std::string> files;
  std::string out;
  auto app = cli::make_app("convert-model",
                           "Converts model files from the old libtorch archive format (a zip) to FeudalNav weight\n"
                           "files (named tensors and a JSON header, no code), which every other command reads.\n"
                           "Each FILE is replaced, unless --out names the one output. Convert only files you made.");
  app->add_option("FILE", files, "old model files (libtorch archives)")->required();
  cli::out(*app, out, "write the converted model here instead of replacing FILE (one FILE only)");
  return cli::run("convert-model", *app, argv, [&] {
    if (!out.empty() && files.size() != 1) throw UsageError("--out takes one FILE; without it each FILE is replaced");
    for (const auto& f : files) {
      nets::Net::convert_legacy(f, out.empty() ? f : out);
      std::cout << "converted " << f << (out.empty() ? "" : " to " + out) << "\n";
    }
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("convert-model", "convert old libtorch model archives to FeudalNav weight files", run_convert_model);
}  // namespace fn::tools
