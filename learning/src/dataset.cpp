#include "feudalnav/learning/dataset.hpp"

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "cache_file.hpp"
#include "feudalnav/actors/agent/net_input.hpp"
#include "feudalnav/nets/net.hpp"

namespace fn::learning {
namespace {

constexpr char kMagic[8] = {'F', 'N', 'F', 'R', 'A', 'M', 'E', '1'};

struct Planes {
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> depth;
  int image_width = 0, image_height = 0;
};

std::string cache_file(const LavnTrajectory& t, int w, int h) {
  return (std::filesystem::path(t.directory) / ("frames_" + std::to_string(w) + "x" + std::to_string(h) + ".bin")).string();
}

bool read_cache(const std::string& file, std::size_t frames, std::size_t plane, Planes& p) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  char magic[8];
  std::uint64_t n = 0, pl = 0;
  std::int32_t iw = 0, ih = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&n), 8).read(reinterpret_cast<char*>(&pl), 8);
  in.read(reinterpret_cast<char*>(&iw), 4).read(reinterpret_cast<char*>(&ih), 4);
  if (!in || std::memcmp(magic, kMagic, 8) != 0 || n != frames || pl != plane) return false;  // stale: rebuild
  if (iw < 1 || ih < 1 || iw > 1 << 15 || ih > 1 << 15) return false;                       // damaged: rebuild
  p.rgb.resize(frames * plane * 3);
  p.depth.resize(frames * plane);
  in.read(reinterpret_cast<char*>(p.rgb.data()), std::streamsize(p.rgb.size()));
  in.read(reinterpret_cast<char*>(p.depth.data()), std::streamsize(p.depth.size() * 2));
  p.image_width = iw, p.image_height = ih;
  return bool(in);
}

void write_cache(const std::string& file, std::size_t frames, std::size_t plane, const Planes& p) {
  write_cache_file(file, [&](std::ostream& out) {  // another training may write the same cache
    const std::uint64_t n = frames, pl = plane;
    const std::int32_t iw = p.image_width, ih = p.image_height;
    out.write(kMagic, 8);
    out.write(reinterpret_cast<const char*>(&n), 8).write(reinterpret_cast<const char*>(&pl), 8);
    out.write(reinterpret_cast<const char*>(&iw), 4).write(reinterpret_cast<const char*>(&ih), 4);
    out.write(reinterpret_cast<const char*>(p.rgb.data()), std::streamsize(p.rgb.size()));
    out.write(reinterpret_cast<const char*>(p.depth.data()), std::streamsize(p.depth.size() * 2));
  });
}

Planes make_planes(const LavnTrajectory& t, int w, int h, const std::function<void()>& per_frame) {
  Planes p;
  const std::size_t plane = std::size_t(w) * h;
  std::vector<float> f;
  for (std::size_t i = 0; i < t.frames.size(); ++i) {
    const LavnImages im = load_frame(t, i);
    if (i == 0) p.image_width = im.width, p.image_height = im.height;
    if (im.width != p.image_width || im.height != p.image_height)
      throw std::runtime_error(frame_rgb_file(t, t.frames[i]) + ": " + std::to_string(im.width) + "x" +
                               std::to_string(im.height) + ", the trajectory's first frame is " +
                               std::to_string(p.image_width) + "x" + std::to_string(p.image_height));
    f.clear();
    agent::append_frame(im.rgb.data(), im.depth.data(), im.width, im.height, nullptr, 0, 0, 4, w, h, f);
    for (std::size_t k = 0; k < 3 * plane; ++k) p.rgb.push_back(std::uint8_t(std::lround(f[k] * 255.0f)));
    for (std::size_t k = 0; k < plane; ++k) p.depth.push_back(std::uint16_t(std::lround(f[3 * plane + k] * 65535.0f)));
    if (per_frame) per_frame();
  }
  return p;
}

}  // namespace

int FrameSet::earlier(int frame, int back) const {
  const int start = first[std::size_t(trajectory[std::size_t(frame)])];
  return std::max(start, frame - back);
}

void FrameSet::append(int frame, int frame_channels, float* out) const {
  const std::size_t n = plane(), i = std::size_t(frame);
  for (std::size_t k = 0; k < 3 * n; ++k) out[k] = rgb[i * 3 * n + k] * (1.0f / 255.0f);
  if (frame_channels >= 4)
    for (std::size_t k = 0; k < n; ++k) out[3 * n + k] = depth[i * n + k] * (1.0f / 65535.0f);
  if (frame_channels >= 7) {
    if (map.empty()) throw std::logic_error("frame set has no memory proxy maps: build them first");
    for (std::size_t k = 0; k < 3 * n; ++k) out[4 * n + k] = map[i * 3 * n + k] * (1.0f / 255.0f);
  }
}

FrameSet load_frame_set(const std::vector<std::string>& dirs, int width, int height, int threads,
                        const std::function<void(long, long)>& progress) {
  FrameSet s;
  s.width = width, s.height = height;
  for (const auto& d : dirs) s.trajectories.push_back(read_trajectory(d));
  long total = 0;
  for (const auto& t : s.trajectories) total += long(t.frames.size());
  std::vector<Planes> planes(s.trajectories.size());
  std::atomic<std::size_t> next{0};
  std::atomic<long> done{0};
  std::mutex error_mutex;
  std::string error;
  auto work = [&] {
    for (std::size_t i; (i = next++) < s.trajectories.size();) {
      try {
        const auto& t = s.trajectories[i];
        const std::string file = cache_file(t, width, height);
        if (read_cache(file, t.frames.size(), s.plane(), planes[i])) {
          if (progress) progress(done += long(t.frames.size()), total);
          continue;
        }
        planes[i] = make_planes(t, width, height, [&] {
          if (progress) progress(++done, total);
        });
        write_cache(file, t.frames.size(), s.plane(), planes[i]);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty()) error = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, threads); ++i) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  for (std::size_t i = 0; i < s.trajectories.size(); ++i) {
    const auto& t = s.trajectories[i];
    const auto& p = planes[i];
    if (i == 0) s.image_width = p.image_width, s.image_height = p.image_height;
    if (p.image_width != s.image_width || p.image_height != s.image_height)
      throw std::runtime_error(t.directory + ": observations are " + std::to_string(p.image_width) + "x" +
                               std::to_string(p.image_height) + ", the first trajectory's " + std::to_string(s.image_width) +
                               "x" + std::to_string(s.image_height));
    s.first.push_back(int(s.size()));
    s.rgb.insert(s.rgb.end(), p.rgb.begin(), p.rgb.end());
    s.depth.insert(s.depth.end(), p.depth.begin(), p.depth.end());
    for (const auto& f : t.frames) {
      if (!(f.click_x >= 0 && f.click_y >= 0 && f.click_x < float(p.image_width) && f.click_y < float(p.image_height)))
        throw std::runtime_error((std::filesystem::path(t.directory) / "worker_graph.json").string() + ": node" +
                                 std::to_string(f.id) + "'s click (" + std::to_string(f.click_x) + ", " +
                                 std::to_string(f.click_y) + ") is outside its " + std::to_string(p.image_width) + "x" +
                                 std::to_string(p.image_height) + " image");
      s.click.push_back(f.click_x / float(p.image_width));
      s.click.push_back(f.click_y / float(p.image_height));
      s.position.push_back(f.location);
      s.yaw.push_back(f.orientation);
      s.trajectory.push_back(int(i));
    }
  }
  return s;
}

void fill_variant(const FrameSet& set, const std::string& variant, const std::vector<int>& rows, float* out) {
  const int channels = nets::variant_frame_channels(variant), frames = nets::variant_frames(variant);
  const std::size_t per_frame = std::size_t(channels) * set.plane();
  for (int row : rows)
    for (int k = frames - 1; k >= 0; --k) {  // oldest first, the current frame last
      set.append(set.earlier(row, k), channels, out);
      out += per_frame;
    }
}

}  // namespace fn::learning
