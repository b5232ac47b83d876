// libFuzzer target: the ROS map_server reader (map.yaml + its image) and the
// extrusion of the map into a scene. An input is the YAML text, optionally
// followed by a line "#IMAGE" and the image's bytes, which are written as
// map.pgm beside it (the seeds' YAML names that image).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "feudalnav/sim/occupancy_map.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char kSeparator[] = "\n#IMAGE\n";
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find(kSeparator);
  const std::size_t yaml_size = cut == std::string::npos ? size : cut;
  const std::size_t image_at = cut == std::string::npos ? size : cut + std::strlen(kSeparator);
  const std::string yaml = fn::fuzz::write_scratch("map.yaml", data, yaml_size);
  fn::fuzz::write_scratch("map.pgm", data + image_at, size - image_at);
  try {
    (void)fn::sim::load_occupancy_map_scene(yaml);
  } catch (const std::runtime_error&) {
    // Refused with a message naming the file. Expected.
  }
  return 0;
}
