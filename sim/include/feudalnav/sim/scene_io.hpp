// Scene specs and scene files.
//
// A scene spec names a world:
//   gen:<split>/<index>   a generated house of a split (gen:test/3), see house_generator.hpp
//   gen:seed/<n>          a generated house from any seed
//   <path>.glb|.gltf|.obj a mesh file, loaded with assimp and converted to Habitat's convention
//   <path>.yaml           a ROS map_server occupancy map, extruded to walls (occupancy_map.hpp)
//
// Mesh files and Habitat: Gibson and Matterport .glb files store their vertices
// with gravity along -Z (a habitat-lab maintainer: "gibson (and mp3d) are -Z
// gravity meshes. Habitat rotates these to -Y", facebookresearch/habitat-lab
// issue 337). The rotation used here is -90 deg about X,
// (x, y, z)_file -> (x, z, -y)_habitat: file +Z becomes up and file +Y becomes
// Habitat's forward (-Z). Episode positions in the NRNS/Habitat JSON files are
// in that rotated frame. `MeshUp::ZUp` (the default for .glb/.gltf) applies it.
// glTF files made to the glTF spec (Y-up, e.g. our own exports) are marked by
// our exporter ("asset.extras.feudalnav_up": "y") and load unrotated.
// Unverified here: that habitat-sim's stage frame for these files is exactly
// this rotation and not one that also turns 180 deg about Y. Check it against
// one NRNS episode on a real Gibson scene (start points must land on the floor).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

enum class MeshUp {
  Auto,  ///< .glb/.gltf: Z-up (Gibson) unless the file says it is ours and Y-up; .obj: Y-up
  YUp,   ///< file already in Habitat's frame
  ZUp,   ///< rotate (x, y, z) -> (x, z, -y), as Habitat does for Gibson scans
};

/// Loads the world a spec names. Generated houses are cached (the same spec
/// returns the same shared Scene). Throws std::runtime_error naming the spec
/// or file and what is wrong.
std::shared_ptr<const Scene> load_scene(const std::string& spec);

/// Loads a mesh file (.glb, .gltf, .obj, anything assimp reads) with its
/// textures. Throws std::runtime_error naming the file on any problem.
Scene load_mesh_file(const std::string& path, MeshUp up = MeshUp::Auto);

/// Writes Wavefront OBJ + MTL + one PNG per texture (procedural materials are
/// baked to PNG tiles). `path` ends in .obj; the rest go beside it.
void export_obj(const Scene& scene, const std::string& path);
/// Writes a binary glTF 2.0 file (Y-up, metres) with textures embedded as PNG.
void export_glb(const Scene& scene, const std::string& path);

/// The specs of a split: same as split_scene_specs() (house_generator.hpp).
std::vector<std::string> list_scene_specs(const std::string& split);

}  // namespace fn::sim
