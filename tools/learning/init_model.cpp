// `feudalnav init-model`: a network with seeded, untrained weights in the
// model-file format the graphs read: the untrained-encoder baseline, a
// starting point for training, and what throughput is measured with (a
// forward pass costs the same whatever the weights).
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/nets/net.hpp"

namespace fn::tools {
namespace {

int run_init_model(const std::vector<std::string>& argv) {
  nets::NetSpec spec;
  std::uint64_t seed = 1;
  std::string out;
  auto app = cli::make_app("init-model",
                           "Writes a ResNet-18 with seeded, untrained weights as a FeudalNav model file: a WayNet\n"
                           "(--kind waynet: 2 outputs, the click pixel) or an encoder (--kind encoder, --outputs D\n"
                           "features) for one input variant (rgb, rgbd, rgbd3, rgbd_mpm, rgbd_mpm3).");
  app->add_option("--kind", spec.kind, "waynet or encoder")->capture_default_str();
  app->add_option("--variant", spec.variant, "input variant")->capture_default_str();
  cli::integer(*app, "--width", spec.width, "channels of the first ResNet stage (64 = full)")->capture_default_str();
  cli::integer(*app, "--input-width", spec.input_width, "input width, pixels")->capture_default_str();
  cli::integer(*app, "--input-height", spec.input_height, "input height, pixels")->capture_default_str();
  cli::integer(*app, "--outputs", spec.outputs, "outputs (default: 2 for a WayNet, 128 features for an encoder)")
      ->default_str("");  // the default depends on --kind
  cli::seed(*app, seed, "weight initialisation seed");
  cli::out(*app, out, "model file to write (required)");
  return cli::run("init-model", *app, argv, [&] {
    if (out.empty()) throw UsageError("--out is required: the model file to write");
    if (spec.kind == "bc")  // its GRU and action head are sized by training
      throw UsageError("--kind bc: a behaviour-cloning network is made by `feudalnav train bc`");
    if (spec.kind != "waynet" && spec.kind != "encoder")
      throw UsageError("--kind must be waynet or encoder, got '" + spec.kind + "'");
    if (spec.kind == "encoder" && app->count("--outputs") == 0) spec.outputs = 128;
    try {
      spec.check();
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    nets::Net(spec, seed).save(out);
    std::cout << "wrote " << out << ": untrained " << spec.kind << " " << spec.variant << ", width " << spec.width
              << ", input " << spec.input_width << "x" << spec.input_height << ", " << spec.outputs << " outputs\n";
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("init-model", "write a seeded, untrained network as a model file", run_init_model);
}  // namespace fn::tools
