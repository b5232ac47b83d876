// Scene specs and scene files.
//
// A scene spec names a world:
//   gen:<split>/<index>   a generated house of a split (gen:test/3), see house_generator.hpp
//   gen:seed/<n>          a generated house from any seed
//   <path>.glb|.gltf|.obj a mesh file, loaded with assimp and converted to Habitat's convention
//   <path>.yaml           a ROS map_server occupancy map, extruded to walls (occupancy_map.hpp)
//
// Mesh files and Habitat (checked against habitat-sim, see docs/sim-navigation.md,
// "Checked against Habitat/NRNS"): habitat-sim decides a stage's frame from its
// file name. A name ending in ".glb" is taken to be an MP3D/Gibson scan with
// gravity along -Z: its frame is up = +Z, front = +Y
// (StageAttributesManager::setDefaultAssetNameBasedAttributes, and
// AssetInfo::fromPath in older releases), and the mesh is rotated from that
// frame into Habitat's (up +Y, front -Z). That rotation is exactly -90 deg about
// X, (x, y, z)_file -> (x, z, -y)_habitat, with no extra turn about Y. Every
// other extension (.gltf, .obj, .ply) keeps the identity frame. Episode
// positions in NRNS/Habitat JSON files are in the rotated frame.
// `MeshUp::Auto` therefore rotates .glb files and nothing else, except our own
// exports, which are Y-up and marked ("asset.extras.feudalnav_up": "y").
// Note: a scene-dataset config can override the frame per stage ("up" /
// "front"); Gibson in NRNS is loaded without one, so the .glb default applies.
// Force either frame with MeshUp::YUp / MeshUp::ZUp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

enum class MeshUp {
  Auto,  ///< as habitat-sim: .glb is Z-up (Gibson/MP3D) unless it is our own Y-up export; others Y-up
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
/// How export_glb writes a scene.
enum class GlbStyle {
  FeudalNav,  ///< Y-up, marked as ours, with each mesh's kind and room and the room list
  Gibson,     ///< as a Gibson/MP3D scan for Habitat: gravity along -Z, no marks, kinds or rooms
};

/// Writes a binary glTF 2.0 file (metres) with textures embedded as PNG. A Gibson-style
/// file loads through the same path as a real scan (MeshUp::Auto rotates it to Y-up and
/// the walkable surfaces are found from the geometry alone).
void export_glb(const Scene& scene, const std::string& path, GlbStyle style = GlbStyle::FeudalNav);

/// The specs of a split: same as split_scene_specs() (house_generator.hpp).
std::vector<std::string> list_scene_specs(const std::string& split);

}  // namespace fn::sim
