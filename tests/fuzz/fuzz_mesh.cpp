// libFuzzer target: the mesh loader (GLB, glTF and OBJ through our checks and
// assimp). The first byte picks the file's extension, which decides the
// importer; the rest is the file.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "feudalnav/sim/scene_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kNames[] = {"mesh.glb", "mesh.gltf", "mesh.obj"};
  const std::string path = fn::fuzz::write_scratch(kNames[data[0] % 3], data + 1, size - 1);
  try {
    (void)fn::sim::load_mesh_file(path);
  } catch (const std::runtime_error&) {
    // Refused with a message naming the file. Expected.
  }
  return 0;
}
