// Export to OBJ (+MTL +PNG) and binary glTF 2.0. Procedural materials have no
// equivalent in either format, so each is baked into a seamless-enough PNG
// tile and the UVs are scaled to repeat it.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "feudalnav/sim/scene_io.hpp"
#include "shading.hpp"

namespace fn::sim {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw std::runtime_error(file + ": " + what); }

/// How one material is written: an image (scene texture or baked tile) and a UV scale.
struct ExportMaterial {
  cv::Mat bgr;          // empty: colour only
  float uv_scale = 1.0f;
  Eigen::Vector3f colour{1, 1, 1};
};

ExportMaterial prepare(const Scene& s, const Material& m) {
  ExportMaterial e;
  if (m.texture >= 0 && m.texture < static_cast<int>(s.textures.size())) {
    const Texture& t = s.textures[m.texture];
    e.bgr.create(t.height, t.width, CV_8UC3);
    for (int y = 0; y < t.height; ++y)
      for (int x = 0; x < t.width; ++x) {
        const std::uint8_t* p = &t.rgb[(static_cast<std::size_t>(y) * t.width + x) * 3];
        e.bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(p[2], p[1], p[0]);
      }
    e.colour = m.albedo;
    return e;
  }
  if (m.pattern == Material::Pattern::Solid) {
    e.colour = m.albedo;
    return e;
  }
  // Cells per tile: checker repeats every 2, stripes/tiles every 1; noise and wood are baked over 4.
  const float cells = m.pattern == Material::Pattern::Checker ? 2.0f
                      : (m.pattern == Material::Pattern::Stripes || m.pattern == Material::Pattern::Tiles) ? 1.0f
                                                                                                          : 4.0f;
  const int n = 256;
  e.bgr.create(n, n, CV_8UC3);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const Eigen::Vector3f c = detail::pattern_colour(m, (x + 0.5f) * cells / n, (y + 0.5f) * cells / n, 0.0f);
      e.bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(std::clamp(c.z(), 0.0f, 1.0f) * 255),
                                            static_cast<unsigned char>(std::clamp(c.y(), 0.0f, 1.0f) * 255),
                                            static_cast<unsigned char>(std::clamp(c.x(), 0.0f, 1.0f) * 255));
    }
  e.uv_scale = m.pattern_scale / cells;
  return e;
}

std::vector<unsigned char> png_bytes(const cv::Mat& bgr) {
  std::vector<unsigned char> out;
  if (!cv::imencode(".png", bgr, out)) throw std::runtime_error("PNG encoding failed");
  return out;
}

const char* kind_name(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::Floor: return "floor";
    case SurfaceKind::Wall: return "wall";
    case SurfaceKind::Ceiling: return "ceiling";
    case SurfaceKind::Furniture: return "furniture";
    case SurfaceKind::Decoration: return "decoration";
    default: return "other";
  }
}

std::string safe(std::string s) {
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return s.empty() ? "unnamed" : s;
}

}  // namespace

void export_obj(const Scene& s, const std::string& path) {
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.parent_path().empty() ? "." : p.parent_path();
  const std::string stem = p.stem().string();
  std::ofstream obj(path), mtl(dir / (stem + ".mtl"));
  if (!obj) fail(path, "cannot write");
  if (!mtl) fail((dir / (stem + ".mtl")).string(), "cannot write");
  obj << "# FeudalNav scene '" << s.name << "' (Y up, metres)\nmtllib " << stem << ".mtl\n";
  std::vector<ExportMaterial> mats;
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    mats.push_back(prepare(s, s.materials[i]));
    const auto& e = mats.back();
    const std::string mname = "m" + std::to_string(i) + "_" + safe(s.materials[i].name);
    mtl << "newmtl " << mname << "\nKd " << e.colour.x() << " " << e.colour.y() << " " << e.colour.z() << "\n";
    if (!e.bgr.empty()) {
      const std::string tex = stem + "_tex" + std::to_string(i) + ".png";
      if (!cv::imwrite((dir / tex).string(), e.bgr)) fail((dir / tex).string(), "cannot write texture");
      mtl << "map_Kd " << tex << "\n";
    }
  }
  std::size_t base = 1;
  for (const Mesh& m : s.meshes) {
    if (m.indices.empty()) continue;
    const int mi = std::clamp(m.material, 0, static_cast<int>(s.materials.size()) - 1);
    obj << "o " << safe(m.name) << "\nusemtl m" << mi << "_" << safe(s.materials[mi].name) << "\n";
    for (const auto& v : m.positions) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    const bool uv = m.uvs.size() == m.positions.size();
    const float sc = mats[mi].uv_scale;
    if (uv)
      for (const auto& t : m.uvs) obj << "vt " << t.x() * sc << " " << 1.0f - t.y() * sc << "\n";  // OBJ: v up
    for (std::size_t k = 0; k + 2 < m.indices.size(); k += 3) {
      obj << "f";
      for (int j = 0; j < 3; ++j) {
        const std::size_t id = base + m.indices[k + j];
        obj << " " << id;
        if (uv) obj << "/" << id;
      }
      obj << "\n";
    }
    base += m.positions.size();
  }
  if (!obj) fail(path, "write failed");
}

void export_glb(const Scene& s, const std::string& path, GlbStyle style) {
  const bool gibson = style == GlbStyle::Gibson;
  using nlohmann::json;
  std::vector<unsigned char> bin;
  auto align = [&](std::size_t a) {
    while (bin.size() % a) bin.push_back(0);
  };
  json views = json::array(), accessors = json::array(), meshes = json::array(), nodes = json::array();
  json materials = json::array(), textures = json::array(), images = json::array();
  auto add_view = [&](const void* data, std::size_t bytes, int target) {
    align(4);
    const std::size_t off = bin.size();
    bin.insert(bin.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
    json v = {{"buffer", 0}, {"byteOffset", off}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    views.push_back(v);
    return static_cast<int>(views.size()) - 1;
  };
  std::vector<ExportMaterial> mats;
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    mats.push_back(prepare(s, s.materials[i]));
    const auto& e = mats.back();
    json pbr = {{"baseColorFactor", {e.colour.x(), e.colour.y(), e.colour.z(), 1.0}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 0.9}};
    if (!e.bgr.empty()) {
      const auto png = png_bytes(e.bgr);
      images.push_back({{"bufferView", add_view(png.data(), png.size(), 0)}, {"mimeType", "image/png"}});
      textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
      pbr["baseColorTexture"] = {{"index", textures.size() - 1}};
    }
    materials.push_back({{"name", gibson ? "material_" + std::to_string(i) : s.materials[i].name}, {"pbrMetallicRoughness", pbr}, {"doubleSided", true}});
  }
  if (materials.empty()) materials.push_back({{"name", "default"}});
  int mesh_no = 0;
  for (const Mesh& m : s.meshes) {
    if (m.indices.empty() || m.positions.empty()) continue;
    const int mi = std::clamp(m.material, 0, std::max(0, static_cast<int>(s.materials.size()) - 1));
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
    std::vector<float> pos;
    for (const auto& y_up : m.positions) {
      // Habitat turns a scan's (x, y, z) into (x, z, -y); a Gibson-style file holds the inverse.
      const Eigen::Vector3f v = gibson ? Eigen::Vector3f(y_up.x(), -y_up.z(), y_up.y()) : y_up;
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      pos.insert(pos.end(), {v.x(), v.y(), v.z()});
    }
    json attrs;
    accessors.push_back({{"bufferView", add_view(pos.data(), pos.size() * 4, 34962)}, {"componentType", 5126},
                         {"count", m.positions.size()}, {"type", "VEC3"},
                         {"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}});
    attrs["POSITION"] = accessors.size() - 1;
    if (m.uvs.size() == m.positions.size()) {
      std::vector<float> uv;
      const float sc = mi < static_cast<int>(mats.size()) ? mats[mi].uv_scale : 1.0f;
      for (const auto& t : m.uvs) uv.insert(uv.end(), {t.x() * sc, t.y() * sc});
      accessors.push_back({{"bufferView", add_view(uv.data(), uv.size() * 4, 34962)}, {"componentType", 5126},
                           {"count", m.uvs.size()}, {"type", "VEC2"}});
      attrs["TEXCOORD_0"] = accessors.size() - 1;
    }
    accessors.push_back({{"bufferView", add_view(m.indices.data(), m.indices.size() * 4, 34963)},
                         {"componentType", 5125}, {"count", m.indices.size()}, {"type", "SCALAR"}});
    // Unique mesh names so the loader can map extras back.
    const std::string name = gibson ? "mesh_" + std::to_string(mesh_no++) : m.name + "#" + std::to_string(mesh_no++);
    json mesh = {{"name", name},
                 {"primitives", {{{"attributes", attrs}, {"indices", accessors.size() - 1}, {"material", mi}}}}};
    if (!gibson) mesh["extras"] = {{"kind", kind_name(m.kind)}, {"room", m.room}};
    meshes.push_back(mesh);
    nodes.push_back({{"mesh", meshes.size() - 1}, {"name", name}});
  }
  json scene_nodes = json::array();
  for (std::size_t i = 0; i < nodes.size(); ++i) scene_nodes.push_back(i);
  json rooms = json::array();
  for (const Room& r : s.rooms)
    rooms.push_back({{"type", r.type}, {"x0", r.min_xz.x()}, {"z0", r.min_xz.y()}, {"x1", r.max_xz.x()}, {"z1", r.max_xz.y()}});
  align(4);
  json asset = {{"version", "2.0"}, {"generator", "FeudalNav"}};
  if (!gibson) asset["extras"] = {{"feudalnav_up", "y"}, {"scene", s.name}, {"rooms", rooms}};
  json doc = {{"asset", asset},
              {"scene", 0},
              {"scenes", {{{"nodes", scene_nodes}}}},
              {"nodes", nodes},
              {"meshes", meshes},
              {"materials", materials},
              {"accessors", accessors},
              {"bufferViews", views},
              {"buffers", {{{"byteLength", bin.size()}}}},
              {"samplers", {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}}}};
  if (!textures.empty()) {
    doc["textures"] = textures;
    doc["images"] = images;
  }
  std::string js = doc.dump();
  while (js.size() % 4) js.push_back(' ');
  const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(js.size()) + 8 + static_cast<std::uint32_t>(bin.size());
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot write");
  auto w32 = [&](std::uint32_t v) {
    const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                                static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
    out.write(reinterpret_cast<const char*>(b), 4);
  };
  out.write("glTF", 4);
  w32(2);
  w32(total);
  w32(static_cast<std::uint32_t>(js.size()));
  out.write("JSON", 4);
  out.write(js.data(), static_cast<std::streamsize>(js.size()));
  w32(static_cast<std::uint32_t>(bin.size()));
  out.write("BIN\0", 4);
  out.write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
  if (!out) fail(path, "write failed");
}

}  // namespace fn::sim
