#include "feudalnav/learning/waynet_frames.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/learning/evaluation.hpp"
#include "feudalnav/framework/progress.hpp"

namespace fn::learning {

double calibrated_alpha(const std::string& encoder_file) {
  std::ifstream in(encoder_file + ".json");
  if (!in) return -1;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.contains("alpha") ? j["alpha"].get<double>() : -1;
  } catch (const std::exception& e) {
    throw std::runtime_error(encoder_file + ".json: " + e.what());
  }
}

FrameSet load_waynet_frames(const std::vector<std::string>& dirs, int width, int height,
                                      const std::string& variant, const nets::Net* encoder, double alpha) {
  Progress loading("load frames", 1, "frames");
  FrameSet set = learning::load_frame_set(dirs, width, height, 2, [&](long d, long t) {
    loading.set_total(t), loading.update(d);
  });
  loading.finish(std::to_string(set.size()) + " frames of " + std::to_string(dirs.size()) + " trajectories");
  if (!nets::variant_has_map(variant)) return set;
  if (!encoder) throw std::invalid_argument("the " + variant + " variant needs the high-level manager's encoder");
  const auto& es = encoder->spec();
  Progress p("maps: encoder frames", 1, "frames");
  const FrameSet enc = learning::load_frame_set(dirs, es.input_width, es.input_height, 2, [&](long d, long t) {
    p.set_total(t), p.update(d);
  });
  p.finish();
  const std::vector<float> features = learning::encode_frames(*encoder, enc);
  agent::MpmConfig mc;
  mc.alpha = alpha;
  mc.map_width = set.width, mc.map_height = set.height;  // the graph draws the map at WayNet's input size
  learning::build_maps(set, features, es.outputs, mc);
  return set;
}

}  // namespace fn::learning
