// map_server YAML/PGM reading and extrusion to walls, floor and ceiling.
#include "feudalnav/sim/occupancy_map.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "feudalnav/sim/limits.hpp"
#include "feudalnav/sim/mesh_builder.hpp"

namespace fn::sim {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": " + what);
}

/// Reads a binary (P5) or ASCII (P2) PGM strictly, so a bad header gets a
/// precise message instead of OpenCV's silent empty Mat.
cv::Mat read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open image");
  auto token = [&]() {
    std::string t;
    char c;
    while (in.get(c)) {
      if (c == '#') {
        std::string skip;
        std::getline(in, skip);
        continue;
      }
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (!t.empty()) break;
        continue;
      }
      t += c;
    }
    return t;
  };
  const std::string magic = token();
  if (magic != "P5" && magic != "P2") fail(path, "bad PGM header: magic is '" + magic.substr(0, 8) + "', expected P5 or P2");
  auto number = [&](const char* what) {
    const std::string t = token();
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 9)
      fail(path, std::string("bad PGM header: ") + what + " '" + t.substr(0, 12) + "' is not a number");
    return std::stoi(t);
  };
  const int w = number("width"), h = number("height"), maxval = number("maxval");
  if (w <= 0 || h <= 0 || w > 100000 || h > 100000) fail(path, "bad PGM header: size " + std::to_string(w) + "x" + std::to_string(h));
  if (std::uint64_t(w) * std::uint64_t(h) > kMaxMapPixels)
    fail(path, "map image of " + std::to_string(w) + "x" + std::to_string(h) + " pixels, more than " +
                   std::to_string(kMaxMapPixels >> 20) + "M (use a coarser resolution)");
  if (maxval <= 0 || maxval > 65535) fail(path, "bad PGM header: maxval " + std::to_string(maxval));
  const bool wide = maxval > 255;
  if (magic == "P5") {
    // Check the pixel data is there before allocating for it (a bad header must not cost gigabytes).
    const auto here = in.tellg();
    in.seekg(0, std::ios::end);
    const auto remaining = static_cast<long long>(in.tellg() - here);
    in.seekg(here);
    const long long need = static_cast<long long>(w) * h * (wide ? 2 : 1);
    if (remaining < need)
      fail(path, "truncated PGM: header says " + std::to_string(w) + "x" + std::to_string(h) + " (" +
                     std::to_string(need) + " bytes of pixels) but only " + std::to_string(remaining) + " follow");
  } else if (static_cast<long long>(w) * h > 100000000LL) {
    fail(path, "bad PGM header: " + std::to_string(w) + "x" + std::to_string(h) + " is too large for an ASCII PGM");
  }
  cv::Mat img(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int v = 0;
      if (magic == "P5") {
        unsigned char b[2];
        if (!in.read(reinterpret_cast<char*>(b), wide ? 2 : 1))
          fail(path, "truncated PGM: expected " + std::to_string(w * h) + " pixels, got " + std::to_string(y * w + x));
        v = wide ? (b[0] << 8 | b[1]) : b[0];
      } else {
        const std::string t = token();
        if (t.empty()) fail(path, "truncated PGM: ran out of pixel values");
        // A value must be a plain number within maxval: atoi of a longer one overflows, and v * 255 after it.
        if (t.size() > 5 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
            std::stoi(t) > maxval)
          fail(path, "bad PGM pixel value '" + t.substr(0, 12) + "' at (" + std::to_string(x) + ", " + std::to_string(y) +
                         "): expected 0.." + std::to_string(maxval));
        v = std::stoi(t);
      }
      img.at<unsigned char>(y, x) = static_cast<unsigned char>(std::clamp(v * 255 / maxval, 0, 255));
    }
  return img;
}

cv::Mat read_map_image(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!std::filesystem::exists(path)) fail(path, "map image does not exist");
  check_regular_file(path, kMaxMapImageBytes, "map image");
  if (ext == ".pgm") return read_pgm(path);
  cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) fail(path, "cannot decode map image");
  cv::Mat gray;
  if (img.channels() == 1) gray = img;
  else if (img.channels() == 4) cv::cvtColor(img, gray, cv::COLOR_BGRA2GRAY);
  else cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U, 255.0 / 65535.0);
  return gray;
}

template <class T>
T required(const YAML::Node& root, const char* key, const std::string& file) {
  const YAML::Node n = root[key];
  if (!n) fail(file, std::string("missing required key '") + key + "'");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, std::string("key '") + key + "' has a bad value");
  }
}

}  // namespace

OccupancyMap read_occupancy_map(const std::string& yaml_path) {
  if (!std::filesystem::exists(yaml_path)) fail(yaml_path, "no such file");
  check_regular_file(yaml_path, std::uint64_t(1) << 20, "map YAML file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    fail(yaml_path, std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) fail(yaml_path, "expected a YAML mapping with image, resolution, origin, ...");
  OccupancyMap m;
  const auto image = required<std::string>(root, "image", yaml_path);
  m.resolution = required<float>(root, "resolution", yaml_path);
  if (!(m.resolution > 0.0f) || !(m.resolution <= 100.0f)) fail(yaml_path, "resolution must be in (0, 100] metres per cell");
  const auto origin = required<std::vector<float>>(root, "origin", yaml_path);
  if (origin.size() != 3) fail(yaml_path, "origin must be [x, y, yaw]");
  for (float v : origin)
    if (!coordinate_ok(v)) fail(yaml_path, "origin has a value beyond 1e5 m (or not finite)");
  m.origin_x = origin[0];
  m.origin_y = origin[1];
  m.origin_yaw = origin[2];
  const int negate = root["negate"] ? required<int>(root, "negate", yaml_path) : 0;
  const double occ = root["occupied_thresh"] ? required<double>(root, "occupied_thresh", yaml_path) : 0.65;
  const double freet = root["free_thresh"] ? required<double>(root, "free_thresh", yaml_path) : 0.196;
  if (!(occ > 0 && occ <= 1 && freet >= 0 && freet < occ)) fail(yaml_path, "need 0 <= free_thresh < occupied_thresh <= 1");
  if (root["mode"]) {
    const auto mode = required<std::string>(root, "mode", yaml_path);
    if (mode != "trinary") fail(yaml_path, "only mode 'trinary' is supported (got '" + mode.substr(0, 40) + "')");
  }
  const std::filesystem::path ip = std::filesystem::path(image).is_absolute()
                                       ? std::filesystem::path(image)
                                       : std::filesystem::path(yaml_path).parent_path() / image;
  m.image_path = ip.string();
  const cv::Mat img = read_map_image(m.image_path);
  if (std::uint64_t(img.cols) * std::uint64_t(img.rows) > kMaxMapPixels)
    fail(m.image_path, "map image of " + std::to_string(img.cols) + "x" + std::to_string(img.rows) + " pixels, more than " +
                           std::to_string(kMaxMapPixels >> 20) + "M (use a coarser resolution)");
  m.width = img.cols;
  m.height = img.rows;
  m.cells.resize(static_cast<std::size_t>(m.width) * m.height);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const double v = img.at<unsigned char>(y, x);
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      m.cells[static_cast<std::size_t>(y) * m.width + x] = p > occ ? 100 : (p < freet ? 0 : -1);
    }
  return m;
}

Scene occupancy_map_scene(const OccupancyMap& map, const OccupancyMapOptions& opt) {
  if (map.width <= 0 || map.height <= 0 || map.cells.size() != static_cast<std::size_t>(map.width) * map.height)
    throw std::runtime_error("occupancy map '" + map.image_path + "' has no cells");
  Scene s;
  s.name = std::filesystem::path(map.image_path).stem().string();
  Material wall;
  wall.name = "map_wall";
  wall.pattern = Material::Pattern::Stripes;
  wall.albedo = {0.82f, 0.78f, 0.7f};
  wall.secondary = {0.62f, 0.6f, 0.56f};
  wall.pattern_scale = 4.0f;
  Material floor;
  floor.name = "map_floor";
  floor.pattern = Material::Pattern::Tiles;
  floor.albedo = {0.7f, 0.66f, 0.6f};
  floor.secondary = {0.35f, 0.33f, 0.3f};
  floor.pattern_scale = 2.0f;
  Material ceil;
  ceil.name = "map_ceiling";
  ceil.pattern = Material::Pattern::Noise;
  ceil.albedo = {0.92f, 0.92f, 0.9f};
  ceil.secondary = {0.82f, 0.82f, 0.8f};
  ceil.pattern_scale = 3.0f;
  if (!opt.floor_image.empty()) {
    // Like a mesh's textures: a regular file of bounded size (a pipe would block the load).
    check_regular_file(opt.floor_image, kMaxTextureFileBytes, "floor image");
    cv::Mat img = cv::imread(opt.floor_image, cv::IMREAD_COLOR);
    if (img.empty()) fail(opt.floor_image, "cannot read floor image");
    Texture t;
    t.name = "floor_image";
    t.width = img.cols;
    t.height = img.rows;
    t.rgb.resize(static_cast<std::size_t>(t.width) * t.height * 3);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        for (int c = 0; c < 3; ++c) t.rgb[(static_cast<std::size_t>(y) * t.width + x) * 3 + c] = img.at<cv::Vec3b>(y, x)[2 - c];
    s.textures.push_back(std::move(t));
    floor.texture = 0;
    floor.albedo = {1, 1, 1};
    floor.pattern = Material::Pattern::Solid;
    floor.pattern_scale = 1.0f;
  }
  s.materials = {wall, floor, ceil};
  Mesh walls, floors, ceilings;
  walls.name = "walls";
  walls.material = 0;
  walls.kind = SurfaceKind::Wall;
  floors.name = "floor";
  floors.material = 1;
  floors.kind = SurfaceKind::Floor;
  ceilings.name = "ceiling";
  ceilings.material = 2;
  ceilings.kind = SurfaceKind::Ceiling;

  // Pixel (px, py) (py = 0 top row) covers map x in origin_x + [px, px+1) * res,
  // map y in origin_y + [H-1-py, H-py) * res, before the origin's yaw.
  const float r = map.resolution, c = std::cos(map.origin_yaw), sn = std::sin(map.origin_yaw);
  auto to_hab = [&](float mx, float my, float y) {
    // Rotate about the origin by yaw, then map frame -> Habitat frame.
    const float wx = map.origin_x + c * mx - sn * my, wy = map.origin_y + sn * mx + c * my;
    return Eigen::Vector3f(wx, y, -wy);
  };
  const bool rotated = std::abs(map.origin_yaw) > 1e-6f;
  const float fw = static_cast<float>(map.width), fh = static_cast<float>(map.height);
  for (int py = 0; py < map.height; ++py) {
    const float my0 = (map.height - 1 - py) * r, my1 = my0 + r;
    for (int run_kind : {100, 0}) {
      int px = 0;
      while (px < map.width) {
        if (map.cells[static_cast<std::size_t>(py) * map.width + px] != run_kind) {
          ++px;
          continue;
        }
        int end = px;
        while (end < map.width && map.cells[static_cast<std::size_t>(py) * map.width + end] == run_kind) ++end;
        const float mx0 = px * r, mx1 = end * r;
        if (run_kind == 100) {
          if (!rotated) {
            const Eigen::Vector3f a = to_hab(mx0, my1, 0), b = to_hab(mx1, my0, opt.wall_height);
            add_box(walls, a.cwiseMin(b), a.cwiseMax(b), false);
          } else {
            // Rotated maps: a box per run built from its 8 rotated corners.
            Mesh box;
            add_box(box, {0, 0, 0}, {1, 1, 1}, false);
            const auto base = static_cast<std::uint32_t>(walls.positions.size());
            for (std::size_t k = 0; k < box.positions.size(); ++k) {
              const auto& q = box.positions[k];
              walls.positions.push_back(to_hab(mx0 + q.x() * (mx1 - mx0), my0 + (1 - q.z()) * (my1 - my0), q.y() * opt.wall_height));
              walls.uvs.push_back(box.uvs[k]);
            }
            for (auto i : box.indices) walls.indices.push_back(base + i);
          }
        } else {
          // Floor UVs span the whole image so a draped floor_image lines up with the map.
          const Eigen::Vector2f t0(px / fw, (py + 1) / fh), t1(end / fw, (py + 1) / fh), t2(end / fw, py / fh),
              t3(px / fw, py / fh);
          const Eigen::Vector2f s0(mx0, my0), s1(mx1, my0), s2(mx1, my1), s3(mx0, my1);
          const bool img = !opt.floor_image.empty();
          add_quad_uv(floors, to_hab(mx0, my0, 0), to_hab(mx1, my0, 0), to_hab(mx1, my1, 0), to_hab(mx0, my1, 0),
                      img ? t0 : s0, img ? t1 : s1, img ? t2 : s2, img ? t3 : s3);
          if (opt.ceiling_height > 0)
            add_quad(ceilings, to_hab(mx0, my1, opt.ceiling_height), to_hab(mx1, my1, opt.ceiling_height),
                     to_hab(mx1, my0, opt.ceiling_height), to_hab(mx0, my0, opt.ceiling_height), s3);
        }
        px = end;
      }
    }
  }
  for (Mesh* m : {&walls, &floors, &ceilings})
    if (!m->indices.empty()) s.meshes.push_back(std::move(*m));
  if (s.meshes.empty()) throw std::runtime_error("occupancy map '" + map.image_path + "' has no free or occupied cells");
  return s;
}

Scene load_occupancy_map_scene(const std::string& yaml_path) {
  const OccupancyMap map = read_occupancy_map(yaml_path);
  OccupancyMapOptions opt;
  const YAML::Node root = YAML::LoadFile(yaml_path);
  try {
    if (root["wall_height"]) opt.wall_height = opt.ceiling_height = root["wall_height"].as<float>();
    if (root["floor_image"]) {
      const std::filesystem::path p = root["floor_image"].as<std::string>();
      opt.floor_image = p.is_absolute() ? p.string() : (std::filesystem::path(yaml_path).parent_path() / p).string();
    }
  } catch (const YAML::Exception&) {
    fail(yaml_path, "wall_height or floor_image has a bad value");
  }
  if (!(opt.wall_height > 0.0f && opt.wall_height <= kMaxWallHeight))
    fail(yaml_path, "wall_height must be in (0, 100] metres, got " + std::to_string(opt.wall_height));
  return occupancy_map_scene(map, opt);
}

void write_occupancy_map(const OccupancyMap& map, const std::string& yaml_path) {
  const std::filesystem::path yp(yaml_path);
  const std::filesystem::path pgm = yp.parent_path() / (yp.stem().string() + ".pgm");
  {
    std::ofstream out(pgm, std::ios::binary);
    if (!out) fail(pgm.string(), "cannot write");
    out << "P5\n" << map.width << " " << map.height << "\n255\n";
    for (signed char c : map.cells) out.put(static_cast<char>(c == 100 ? 0 : (c == 0 ? 254 : 205)));
    if (!out) fail(pgm.string(), "write failed");
  }
  std::ofstream y(yaml_path);
  if (!y) fail(yaml_path, "cannot write");
  y << "image: " << pgm.filename().string() << "\nresolution: " << map.resolution << "\norigin: [" << map.origin_x
    << ", " << map.origin_y << ", " << map.origin_yaw << "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!y) fail(yaml_path, "write failed");
}

}  // namespace fn::sim
