#include "feudalnav/learning/lavn.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "feudalnav/sim/agent.hpp"

namespace fn::learning {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// A 500-action trajectory's worker graph is about 150 kB; the published set's largest under 1 MB.
constexpr std::uintmax_t kMaxWorkerGraphBytes = std::uintmax_t(64) << 20;

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": " + what);
}

/// A JSON number as a float, refused when it is not finite as a float (1e39 overflows to inf).
float finite(const json& j, const std::string& file, const std::string& where) {
  const double v = j.get<double>();
  if (!std::isfinite(v) || std::abs(v) > double(std::numeric_limits<float>::max()))
    fail(file, where + " is not a finite number");
  return float(v);
}

Eigen::Vector3f vec3(const json& j, const std::string& file, const std::string& where) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    fail(file, where + " must be an array of 3 numbers");
  return {finite(j[0], file, where), finite(j[1], file, where), finite(j[2], file, where)};
}

/// A value for an error message: a scalar as written, a container by its kind and size
/// (dumping a hostile, deeply nested value would recurse as deep as it is nested).
std::string describe(const json& j) {
  if (j.is_array()) return "an array of " + std::to_string(j.size());
  if (j.is_object()) return "an object of " + std::to_string(j.size()) + " keys";
  const std::string text = j.dump();
  return text.size() > 60 ? text.substr(0, 60) + "..." : text;
}

/// True when a JPEG's data reaches its end-of-image marker. libjpeg decodes a
/// cut-short file with only a warning, as a partly grey image. Walks the
/// markers: segments by their length (an EXIF thumbnail inside APP1 too), each
/// scan's coded data up to the next marker; whatever follows the end is ignored.
bool jpeg_is_complete(const std::vector<unsigned char>& b) {
  std::size_t i = 2;  // after the start-of-image marker
  while (i + 2 <= b.size()) {
    if (b[i] != 0xFF) return false;
    const unsigned char m = b[i + 1];
    if (m == 0xFF) {  // fill byte before a marker
      ++i;
      continue;
    }
    if (m == 0xD9) return true;
    if (m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {  // markers without a length
      i += 2;
      continue;
    }
    if (i + 4 > b.size()) return false;
    const std::size_t length = (std::size_t(b[i + 2]) << 8) | b[i + 3];
    if (length < 2) return false;
    i += 2 + length;
    if (m != 0xDA) continue;
    // Coded data: 0xFF is followed by a stuffed 0x00, a restart marker or fill; anything else is a marker.
    while (i + 1 < b.size() &&
           !(b[i] == 0xFF && b[i + 1] != 0x00 && b[i + 1] != 0xFF && (b[i + 1] < 0xD0 || b[i + 1] > 0xD7)))
      ++i;
    if (i + 1 >= b.size()) return false;
  }
  return false;
}

/// The width and height a PNG's IHDR or a JPEG's frame header declares, read
/// before decoding (so a huge declared image is refused unallocated); false
/// when neither is found.
bool declared_size(const std::vector<unsigned char>& b, std::size_t& w, std::size_t& h) {
  auto be16 = [&](std::size_t i) { return (std::size_t(b[i]) << 8) | b[i + 1]; };
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 24 && std::equal(kPng, kPng + 8, b.begin()) && std::equal(b.begin() + 12, b.begin() + 16, "IHDR")) {
    w = (be16(16) << 16) | be16(18), h = (be16(20) << 16) | be16(22);
    return true;
  }
  if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return false;
  for (std::size_t i = 2; i + 9 < b.size();) {
    if (b[i] != 0xFF) return false;
    const unsigned char m = b[i + 1];
    if (m == 0xFF) { ++i; continue; }
    const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
    if (sof) {
      h = be16(i + 5), w = be16(i + 7);
      return true;
    }
    if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7)) { i += 2; continue; }
    if (m == 0xDA || m == 0xD9) return false;  // coded data before a frame header
    i += 2 + be16(i + 2);
  }
  return false;
}

// A frame may be as large as 4096 x 4096 (the published set's are 640 x 480) and its file 64 MiB.
constexpr std::size_t kMaxImageSide = 4096;
constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t(64) << 20;

cv::Mat read_image(const std::string& file, int flags) {
  if (!fs::is_regular_file(file)) fail(file, "is missing or not a file");
  std::error_code ec;
  if (fs::file_size(file, ec) > kMaxImageFileBytes) fail(file, "is over 64 MiB, more than a frame's image may be");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot be opened");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t w = 0, h = 0;
  if (declared_size(bytes, w, h) && (w > kMaxImageSide || h > kMaxImageSide))
    fail(file, "declares a " + std::to_string(w) + " x " + std::to_string(h) + " image, larger than a frame may be (" +
                   std::to_string(kMaxImageSide) + " x " + std::to_string(kMaxImageSide) + ")");
  const bool jpeg = bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8;
  if (jpeg && !jpeg_is_complete(bytes)) fail(file, "is a truncated JPEG (no end-of-image marker after its data)");
  const cv::Mat image = bytes.empty() ? cv::Mat() : cv::imdecode(bytes, flags);
  if (image.empty()) fail(file, "cannot decode (missing, truncated or not an image)");
  return image;
}

const json& field(const json& obj, const char* name, const std::string& file, const std::string& where) {
  const auto it = obj.find(name);
  if (it == obj.end()) fail(file, where + " has no \"" + name + "\"");
  return *it;
}

std::string resolve(const LavnTrajectory& t, const std::string& path) {
  const fs::path p(path);
  if (p.is_relative()) return (fs::path(t.directory) / p).string();
  if (fs::exists(p)) return path;
  return (fs::path(t.directory) / p.filename()).string();
}

std::string padded(int id) {
  char name[32];
  std::snprintf(name, sizeof name, "%05d", id);
  return name;
}

}  // namespace

std::string trajectory_dir_name(const std::string& scene) {
  std::string s = scene;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return "traj_" + s;
}

LavnTrajectory read_trajectory(const std::string& dir) {
  const std::string file = (fs::path(dir) / "worker_graph.json").string();
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    fail(file, "is not a regular file (a directory, pipe or device; a trajectory's worker_graph.json is a JSON file)");
  if (fs::exists(status) && fs::file_size(file, ec) > kMaxWorkerGraphBytes)
    fail(file, "is over " + std::to_string(kMaxWorkerGraphBytes >> 20) + " MiB, more than a trajectory's worker graph may be");
  std::ifstream in(file);
  if (!in) fail(file, "cannot open (no worker_graph.json in " + dir + ")");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    fail(file, std::string("not valid JSON (truncated or corrupt): ") + e.what());
  }
  if (!j.is_object()) fail(file, "must hold one JSON object");
  LavnTrajectory t;
  t.directory = dir;
  const json& env = field(j, "env_name", file, "the file");
  if (!env.is_string() || env.get<std::string>().empty()) fail(file, "\"env_name\" must be a scene name");
  t.env_name = env.get<std::string>();
  t.start_location = vec3(field(j, "start_location", file, "the file"), file, "\"start_location\"");
  if (auto g = j.find("goal_location"); g != j.end() && !g->is_null()) t.goal_location = vec3(*g, file, "\"goal_location\"");
  for (const auto& [key, node] : j.items()) {
    if (key.rfind("node", 0) != 0) continue;
    const std::string where = "\"" + key + "\"";
    LavnFrame f;
    try {
      std::size_t used = 0;
      f.id = std::stoi(key.substr(4), &used);
      if (used != key.size() - 4 || f.id < 0) throw std::invalid_argument(key);
    } catch (const std::exception&) {
      fail(file, where + " is not node<N> with a whole number N >= 0");
    }
    if (!node.is_object()) fail(file, where + " must be an object");
    const json& img = field(node, "img_path", file, where);
    const json& depth = field(node, "depth_path", file, where);
    if (!img.is_string() || !depth.is_string()) fail(file, where + ": img_path and depth_path must be strings");
    f.rgb_path = img.get<std::string>();
    f.depth_path = depth.get<std::string>();
    f.location = vec3(field(node, "location", file, where), file, where + ".location");
    const json& yaw = field(node, "orientation", file, where);
    if (!yaw.is_number()) fail(file, where + ".orientation must be a number (yaw, radians)");
    f.orientation = finite(yaw, file, where + ".orientation");
    const json& click = field(node, "click_point", file, where);
    if (!click.is_array() || click.size() != 2 || !click[0].is_number() || !click[1].is_number())
      fail(file, where + ".click_point must be [px, py]");
    f.click_x = finite(click[0], file, where + ".click_point");
    f.click_y = finite(click[1], file, where + ".click_point");
    if (auto r = node.find("reason"); r != node.end() && r->is_string()) f.reason = r->get<std::string>();
    t.frames.push_back(std::move(f));
  }
  if (t.frames.empty()) fail(file, "has no node<N> frames");
  std::sort(t.frames.begin(), t.frames.end(), [](const LavnFrame& a, const LavnFrame& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < t.frames.size(); ++i)
    if (t.frames[i].id == t.frames[i - 1].id) fail(file, "node" + std::to_string(t.frames[i].id) + " appears twice");
  if (auto a = j.find("actions"); a != j.end()) {
    if (!a->is_array()) fail(file, "\"actions\" must be an array of action names");
    for (const auto& x : *a) {
      if (!x.is_string() || !sim::action_from_name(x.get<std::string>()))
        fail(file, "\"actions\" holds " + describe(x) + ", not one of stop, move_forward, turn_left, turn_right");
      t.actions.push_back(x.get<std::string>());
    }
  }
  if (auto l = j.find("landmarks"); l != j.end() && !l->is_null()) {
    if (!l->is_array()) fail(file, "\"landmarks\" must be an array of [[px, py], frame_id]");
    for (const auto& x : *l) {
      if (!x.is_array() || x.size() != 2 || !x[0].is_array() || x[0].size() != 2 || !x[0][0].is_number() ||
          !x[0][1].is_number() || !x[1].is_number_integer())
        fail(file, "landmark " + describe(x) + " is not [[px, py], frame_id]");
      const auto frame = x[1].get<std::int64_t>();
      if (frame < 0 || frame > std::numeric_limits<int>::max())
        fail(file, "landmark on frame " + std::to_string(frame) + ", which has no node");
      LavnLandmark m{finite(x[0][0], file, "a landmark"), finite(x[0][1], file, "a landmark"), int(frame)};
      const bool known = std::any_of(t.frames.begin(), t.frames.end(), [&](const LavnFrame& f) { return f.id == m.frame; });
      if (!known) fail(file, "landmark on frame " + std::to_string(m.frame) + ", which has no node");
      t.landmarks.push_back(m);
    }
  }
  for (const auto& f : t.frames) {
    if (!fs::exists(frame_rgb_file(t, f))) fail(file, "node" + std::to_string(f.id) + "'s image " + frame_rgb_file(t, f) + " is missing");
    if (!fs::exists(frame_depth_file(t, f)))
      fail(file, "node" + std::to_string(f.id) + "'s depth image " + frame_depth_file(t, f) + " is missing");
  }
  return t;
}

void write_worker_graph(const LavnTrajectory& t, const std::string& dir) {
  json j = json::object();
  for (const auto& f : t.frames)
    j["node" + std::to_string(f.id)] = {{"img_path", f.rgb_path},
                                        {"depth_path", f.depth_path},
                                        {"location", {f.location.x(), f.location.y(), f.location.z()}},
                                        {"orientation", f.orientation},
                                        {"click_point", {f.click_x, f.click_y}},
                                        {"reason", f.reason}};
  j["start_location"] = {t.start_location.x(), t.start_location.y(), t.start_location.z()};
  j["goal_location"] = t.goal_location ? json{t.goal_location->x(), t.goal_location->y(), t.goal_location->z()} : json();
  json marks = json::array();
  for (const auto& m : t.landmarks) marks.push_back({{m.x, m.y}, m.frame});
  j["landmarks"] = marks;
  j["actions"] = t.actions;
  j["env_name"] = t.env_name;
  fs::create_directories(dir);
  const fs::path final_path = fs::path(dir) / "worker_graph.json";
  const fs::path tmp = fs::path(dir) / "worker_graph.json.tmp";
  {
    std::ofstream out(tmp);
    if (!out) fail(tmp.string(), "cannot write");
    out << j.dump(1) << "\n";
    if (!out) fail(tmp.string(), "write failed (disk full?)");
  }
  fs::rename(tmp, final_path);
}

std::vector<std::string> find_trajectories(const std::string& root) {
  std::vector<std::string> out;
  if (!fs::is_directory(root)) throw std::runtime_error(root + ": no such directory of trajectories");
  auto scan = [&](const fs::path& d) {
    if (!fs::is_directory(d)) return;
    for (const auto& e : fs::directory_iterator(d))
      if (e.is_directory() && e.path().filename().string().rfind("traj_", 0) == 0 && fs::exists(e.path() / "worker_graph.json"))
        out.push_back(e.path().string());
  };
  if (fs::exists(fs::path(root) / "worker_graph.json")) return {root};
  // Virtual/Gibson and Virtual/Matterport in the published set; Virtual/FeudalNav for ours.
  if (fs::is_directory(fs::path(root) / "Virtual"))
    for (const auto& e : fs::directory_iterator(fs::path(root) / "Virtual")) scan(e.path());
  scan(root);
  std::sort(out.begin(), out.end());
  return out;
}

std::string frame_rgb_file(const LavnTrajectory& t, const LavnFrame& f) { return resolve(t, f.rgb_path); }
std::string frame_depth_file(const LavnTrajectory& t, const LavnFrame& f) { return resolve(t, f.depth_path); }

LavnImages load_frame(const LavnTrajectory& t, std::size_t index) {
  if (index >= t.frames.size()) throw std::out_of_range("frame index past the trajectory's end");
  const LavnFrame& f = t.frames[index];
  const std::string rgb_file = frame_rgb_file(t, f), depth_file = frame_depth_file(t, f);
  const cv::Mat bgr = read_image(rgb_file, cv::IMREAD_COLOR);
  const cv::Mat d = read_image(depth_file, cv::IMREAD_UNCHANGED);
  if (d.cols != bgr.cols || d.rows != bgr.rows)
    fail(depth_file, "is " + std::to_string(d.cols) + "x" + std::to_string(d.rows) + ", its RGB image " +
                         std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  LavnImages im;
  im.width = bgr.cols;
  im.height = bgr.rows;
  im.rgb.resize(std::size_t(im.width) * im.height * 3);
  im.depth.resize(std::size_t(im.width) * im.height);
  for (int y = 0; y < im.height; ++y) {
    const auto* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < im.width; ++x) {
      std::uint8_t* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
      p[0] = row[x][2], p[1] = row[x][1], p[2] = row[x][0];
    }
  }
  cv::Mat gray = d;  // depth in channel 0: gray, or blue of a colour image (OpenCV's BGR order)
  if (d.channels() > 1) cv::extractChannel(d, gray, 0);
  const bool millimetres = gray.depth() == CV_16U;
  if (!millimetres && gray.depth() != CV_8U) fail(depth_file, "depth must be 8-bit or 16-bit");
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      im.depth[std::size_t(y) * im.width + x] =
          millimetres ? gray.at<std::uint16_t>(y, x) * 0.001f : gray.at<std::uint8_t>(y, x) / 255.0f * kLavnDepthRange;
  return im;
}

void write_frame_images(const std::string& dir, LavnFrame& f, int width, int height, const std::uint8_t* rgb,
                        const float* depth, int quality) {
  const std::string stem = padded(f.id);
  f.rgb_path = "rgb_" + stem + ".jpg";
  f.depth_path = "depth_" + stem + ".png";
  cv::Mat bgr(height, width, CV_8UC3);
  for (int i = 0; i < width * height; ++i) {
    auto& p = bgr.at<cv::Vec3b>(i / width, i % width);
    p = cv::Vec3b(rgb[3 * i + 2], rgb[3 * i + 1], rgb[3 * i]);
  }
  cv::Mat mm(height, width, CV_16UC1);
  for (int i = 0; i < width * height; ++i)
    mm.at<std::uint16_t>(i / width, i % width) = std::uint16_t(std::clamp(std::lround(depth[i] * 1000.0f), 0L, 65535L));
  const std::string rgb_file = (fs::path(dir) / f.rgb_path).string(), depth_file = (fs::path(dir) / f.depth_path).string();
  if (!cv::imwrite(rgb_file, bgr, {cv::IMWRITE_JPEG_QUALITY, quality})) fail(rgb_file, "cannot write");
  if (!cv::imwrite(depth_file, mm, {cv::IMWRITE_PNG_COMPRESSION, 1})) fail(depth_file, "cannot write");
}

}  // namespace fn::learning
