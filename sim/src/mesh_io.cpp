// Mesh files through assimp, into Habitat's frame. GLB/glTF headers are
// checked here first so that truncated or foreign files get a precise error,
// and so that our own exports (which carry mesh kinds, rooms and a Y-up mark
// in glTF "extras") load back losslessly.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cv_texture.hpp"
#include "feudalnav/sim/limits.hpp"
#include "feudalnav/sim/scene_io.hpp"

namespace fn::sim {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw std::runtime_error(file + ": " + what); }

std::string ext_of(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// Validates a GLB container and returns its JSON chunk (empty json for non-GLB).
nlohmann::json glb_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  unsigned char h[20];
  if (size < 20 || !in.read(reinterpret_cast<char*>(h), 20)) fail(path, "truncated GLB: file is only " + std::to_string(size) + " bytes");
  auto u32 = [](const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  };
  if (std::memcmp(h, "glTF", 4) != 0) fail(path, "not a GLB file (magic is not 'glTF')");
  if (u32(h + 4) != 2) fail(path, "unsupported GLB version " + std::to_string(u32(h + 4)) + " (need 2)");
  const std::uint32_t declared = u32(h + 8);
  if (declared > size)
    fail(path, "truncated GLB: header declares " + std::to_string(declared) + " bytes but the file has " +
                   std::to_string(size));
  const std::uint32_t json_len = u32(h + 12);
  if (std::memcmp(h + 16, "JSON", 4) != 0) fail(path, "corrupt GLB: first chunk is not JSON");
  if (20ull + json_len > size) fail(path, "truncated GLB: JSON chunk runs past the end of the file");
  std::string js(json_len, '\0');
  in.read(js.data(), json_len);
  try {
    return nlohmann::json::parse(js);
  } catch (const std::exception& e) {
    fail(path, std::string("corrupt GLB: JSON chunk does not parse: ") + e.what());
  }
}


/// Deepest glTF node hierarchy a scene may have: assimp walks it recursively, and 20,000 levels
/// took its stack. Real scans are a few levels deep.
constexpr int kMaxNodeDepth = 256;

/// Refuses a node hierarchy deeper than kMaxNodeDepth (walked without recursion, cycles stop it).
void check_node_depth(const nlohmann::json& gltf, const std::string& path) {
  if (!gltf.is_object() || !gltf.contains("nodes") || !gltf["nodes"].is_array()) return;
  const auto& nodes = gltf["nodes"];
  const std::size_t n = nodes.size();
  std::vector<int> depth(n, 0);  // 0 = not reached yet
  std::vector<std::size_t> is_child(n, 0);
  for (const auto& node : nodes)
    if (node.is_object() && node.contains("children") && node["children"].is_array())
      for (const auto& c : node["children"])
        if (c.is_number_unsigned() && c.get<std::size_t>() < n) is_child[c.get<std::size_t>()] = 1;
  std::vector<std::size_t> stack;
  for (std::size_t r = 0; r < n; ++r)
    if (!is_child[r]) depth[r] = 1, stack.push_back(r);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    if (depth[i] > kMaxNodeDepth)
      fail(path, "node hierarchy deeper than " + std::to_string(kMaxNodeDepth) + " levels (node " + std::to_string(i) + ")");
    const auto& node = nodes[i];
    if (!node.is_object() || !node.contains("children") || !node["children"].is_array()) continue;
    for (const auto& c : node["children"]) {
      if (!c.is_number_unsigned() || c.get<std::size_t>() >= n) continue;  // assimp's validation names these
      const std::size_t k = c.get<std::size_t>();
      if (depth[k] != 0) continue;  // reached already (a cycle or a shared child): assimp refuses cycles
      depth[k] = depth[i] + 1;
      stack.push_back(k);
    }
  }
}

/// assimp's OBJ material reader dereferences the current material for every statement, and
/// crashes on one before the first `newmtl`. Refuse such an MTL, naming it and its line.
void check_obj_materials(const std::string& obj_path) {
  std::ifstream obj(obj_path);
  for (std::string line; std::getline(obj, line);) {
    std::istringstream words(line);
    std::string key, file;
    if (!(words >> key) || key != "mtllib") continue;
    while (words >> file) {
      const std::string mtl = (std::filesystem::path(obj_path).parent_path() / file).string();
      if (!std::filesystem::exists(mtl)) continue;  // assimp warns and uses default materials
      check_regular_file(mtl, kMaxMeshFileBytes, "material library of " + obj_path);  // a FIFO would be read for ever
      std::ifstream in(mtl);
      int number = 0;
      for (std::string m; std::getline(in, m);) {
        ++number;
        std::istringstream w(m);
        std::string first;
        if (!(w >> first) || first[0] == '#') continue;
        if (first == "newmtl") break;
        // Name the statement only when it is one of MTL's own: the file may be any file the OBJ
        // names (mtllib ../../etc/passwd), and its contents are not ours to echo.
        static const std::set<std::string> kStatements = {"Ka", "Kd", "Ks", "Ke", "Ns", "Ni", "d", "Tr", "Tf", "illum",
                                                          "map_Ka", "map_Kd", "map_Ks", "map_Ns", "map_d", "map_bump",
                                                          "bump", "disp", "decal", "refl", "norm"};
        fail(mtl, "line " + std::to_string(number) + ": " +
                      (kStatements.count(first) ? "'" + first + "'" : std::string("a statement")) +
                      " before any newmtl (no material to apply it to; is it a material library?)");
      }
    }
  }
}

SurfaceKind kind_from(const std::string& s) {
  if (s == "floor") return SurfaceKind::Floor;
  if (s == "wall") return SurfaceKind::Wall;
  if (s == "ceiling") return SurfaceKind::Ceiling;
  if (s == "furniture") return SurfaceKind::Furniture;
  if (s == "decoration") return SurfaceKind::Decoration;
  return SurfaceKind::Other;
}

/// Refuses a glTF whose external buffers (assimp reads them whole) are not
/// regular files of a bounded size; data: URIs and the GLB chunk are inline.
void check_gltf_buffers(const nlohmann::json& gltf, const std::string& path) {
  if (!gltf.is_object() || !gltf.contains("buffers") || !gltf["buffers"].is_array()) return;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const auto& b : gltf["buffers"]) {
    if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
    const std::string uri = b["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) continue;
    check_regular_file((dir / uri).string(), kMaxMeshFileBytes, "glTF buffer of " + path);
  }
}

}  // namespace

Scene load_mesh_file(const std::string& path, MeshUp up) {
  if (!std::filesystem::exists(path)) fail(path, "no such file");
  if (std::filesystem::is_directory(path)) fail(path, "is a directory, not a mesh file");
  check_regular_file(path, kMaxMeshFileBytes, "mesh file");
  const std::string ext = ext_of(path);
  nlohmann::json gltf;
  if (ext == ".glb") gltf = glb_json(path);
  if (ext == ".gltf") {
    std::ifstream in(path);
    try {
      gltf = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      fail(path, std::string("corrupt glTF: JSON does not parse: ") + e.what());
    }
  }
  check_node_depth(gltf, path);
  check_gltf_buffers(gltf, path);
  if (ext == ".obj") check_obj_materials(path);
  bool ours = false;
  if (gltf.is_object() && gltf.contains("asset") && gltf["asset"].is_object()) {
    const auto& a = gltf["asset"];
    ours = a.contains("extras") && a["extras"].is_object() && a["extras"].contains("feudalnav_up") &&
           a["extras"]["feudalnav_up"] == "y";
  }
  // habitat-sim gives a stage whose file name ends in ".glb" the frame up = +Z, front = +Y (it assumes
  // an MP3D/Gibson scan); any other extension, .gltf included, keeps the identity frame (Y up, -Z front).
  if (up == MeshUp::Auto) up = ext == ".glb" && !ours ? MeshUp::ZUp : MeshUp::YUp;

  Assimp::Importer imp;
  const aiScene* as = nullptr;
  try {  // a corrupt count makes assimp's own containers throw (length_error, bad_alloc): name the file
    as = imp.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                                aiProcess_FlipUVs | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  } catch (const std::exception& e) {
    fail(path, std::string("cannot load mesh (corrupt sizes or counts?): ") + e.what());
  }
  if (!as || (as->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !as->mRootNode)
    fail(path, std::string("cannot load mesh: ") + (imp.GetErrorString()[0] ? imp.GetErrorString() : "unknown assimp error"));

  Scene s;
  s.name = std::filesystem::path(path).stem().string();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  std::map<std::string, int> tex_by_path;
  auto load_tex = [&](const std::string& tp) -> int {
    if (auto it = tex_by_path.find(tp); it != tex_by_path.end()) return it->second;
    cv::Mat img;
    if (const aiTexture* et = as->GetEmbeddedTexture(tp.c_str())) {
      if (et->mHeight == 0) {
        cv::Mat raw(1, static_cast<int>(et->mWidth), CV_8UC1, const_cast<aiTexel*>(et->pcData));
        img = cv::imdecode(raw, cv::IMREAD_COLOR);
      } else {
        img.create(static_cast<int>(et->mHeight), static_cast<int>(et->mWidth), CV_8UC3);
        for (unsigned y = 0; y < et->mHeight; ++y)
          for (unsigned x = 0; x < et->mWidth; ++x) {
            const aiTexel& t = et->pcData[y * et->mWidth + x];
            img.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x)) = cv::Vec3b(t.b, t.g, t.r);
          }
      }
    } else {
      const std::filesystem::path p = std::filesystem::path(tp).is_absolute() ? std::filesystem::path(tp)
                                                                                : std::filesystem::path(dir) / tp;
      // A FIFO or device would be read for ever: such a texture counts as missing.
      if (is_regular_file_within(p.string(), kMaxTextureFileBytes)) img = cv::imread(p.string(), cv::IMREAD_COLOR);
    }
    // A missing or unreadable texture falls back to the material colour, as viewers do.
    const int id = img.empty() ? -1 : static_cast<int>(s.textures.size());
    if (!img.empty()) s.textures.push_back(detail::texture_from_bgr(img, tp));
    tex_by_path[tp] = id;
    return id;
  };
  for (unsigned i = 0; i < as->mNumMaterials; ++i) {
    const aiMaterial* am = as->mMaterials[i];
    Material m;
    aiString name;
    m.name = am->Get(AI_MATKEY_NAME, name) == AI_SUCCESS ? name.C_Str() : "material" + std::to_string(i);
    aiColor4D c;
    if (am->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || am->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
      m.albedo = {c.r, c.g, c.b};
    aiString tp;
    if (am->GetTexture(aiTextureType_BASE_COLOR, 0, &tp) == AI_SUCCESS ||
        am->GetTexture(aiTextureType_DIFFUSE, 0, &tp) == AI_SUCCESS)
      m.texture = load_tex(tp.C_Str());
    s.materials.push_back(m);
  }
  if (s.materials.empty()) s.materials.emplace_back();
  // Our own exports carry kind/room per mesh and the room list.
  std::map<std::string, std::pair<SurfaceKind, int>> extras;
  try {  // a hand-edited file may give any of these the wrong type: name the file and the field
    if (ours && gltf.contains("meshes"))
      for (const auto& gm : gltf["meshes"])
        if (gm.contains("name") && gm.contains("extras") && gm["extras"].is_object())
          extras[gm["name"].get<std::string>()] = {kind_from(gm["extras"].value("kind", "")), gm["extras"].value("room", -1)};
    if (ours && gltf["asset"]["extras"].contains("rooms"))
      for (const auto& r : gltf["asset"]["extras"]["rooms"])
        s.rooms.push_back(Room{r.value("type", ""), {r.value("x0", 0.0f), r.value("z0", 0.0f)}, {r.value("x1", 0.0f), r.value("z1", 0.0f)}});
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("a mesh name or FeudalNav extra (kind, room, rooms) has the wrong type: ") + e.what());
  }

  for (unsigned i = 0; i < as->mNumMeshes; ++i) {
    const aiMesh* am = as->mMeshes[i];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || am->mNumFaces == 0) continue;
    Mesh m;
    m.name = am->mName.C_Str();
    m.material = am->mMaterialIndex < s.materials.size() ? static_cast<int>(am->mMaterialIndex) : 0;
    if (auto it = extras.find(m.name); it != extras.end()) std::tie(m.kind, m.room) = it->second;
    m.positions.reserve(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      if (!coordinate_ok(p.x) || !coordinate_ok(p.y) || !coordinate_ok(p.z))
        fail(path, "mesh '" + m.name + "' has a vertex beyond 1e5 m or not finite (" + std::to_string(p.x) + ", " +
                       std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
      m.positions.push_back(up == MeshUp::ZUp ? Eigen::Vector3f(p.x, p.z, -p.y) : Eigen::Vector3f(p.x, p.y, p.z));
    }
    if (am->HasTextureCoords(0)) {
      m.uvs.reserve(am->mNumVertices);
      for (unsigned v = 0; v < am->mNumVertices; ++v) m.uvs.emplace_back(am->mTextureCoords[0][v].x, am->mTextureCoords[0][v].y);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= am->mNumVertices) fail(path, "mesh '" + m.name + "' has an index out of range");
        m.indices.push_back(face.mIndices[k]);
      }
    }
    s.meshes.push_back(std::move(m));
  }
  if (s.triangle_count() == 0) fail(path, "contains no triangles");
  return s;
}

}  // namespace fn::sim
