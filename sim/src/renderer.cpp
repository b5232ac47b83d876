// Renderer: primary rays in 8-wide Embree packets over 4x2 pixel tiles
// (coherent rays share BVH traversal; measured ~1.4x single rays on this
// machine), then per-pixel shading from per-mesh tables prepared once.
#include "feudalnav/sim/renderer.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shading.hpp"

#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>

namespace fn::sim {

namespace {
constexpr float kPi = 3.14159265358979323846f;
}

Eigen::Vector4f yaw_to_quaternion(float yaw) {
  return Eigen::Vector4f(0.0f, std::sin(yaw * 0.5f), 0.0f, std::cos(yaw * 0.5f));
}

float quaternion_to_yaw(const Eigen::Vector4f& q) {
  // Rotate -Z (the camera's forward) by q and read the heading of the result.
  const Eigen::Quaternionf quat(q.w(), q.x(), q.y(), q.z());
  const Eigen::Vector3f f = quat.normalized() * Eigen::Vector3f(0, 0, -1);
  return std::atan2(-f.x(), -f.z());
}

Eigen::Vector3f yaw_forward(float yaw) { return Eigen::Vector3f(-std::sin(yaw), 0.0f, -std::cos(yaw)); }

struct Renderer::Shading {
  /// Everything shading needs about one triangle, in one 48-byte record, so a
  /// hit costs one cache line instead of a chain of index/UV/normal lookups.
  struct Tri {
    float nx, ny, nz;  // unit geometric normal
    float foot;        // baked-texture UV units per metre
    float u0, v0, du1, dv1, du2, dv2;  // baked-texture UVs: uv = uv0 + b1 * d1 + b2 * d2
    std::int32_t tex;  // index into texs
    std::int32_t planar;  // 1: no UVs; planar world UVs scaled by the material UV scale
  };
  std::vector<Tri> tris;
  std::vector<std::uint32_t> first_tri;  // per mesh: index of its first triangle in tris
  std::vector<detail::Tex8> texs;
};

namespace {

int floor_pow2(int v, int cap) {
  int p = 1;
  while (p * 2 <= v && p * 2 <= cap) p *= 2;
  return p;
}

/// Every material becomes one power-of-two RGB8 texture: image textures are
/// resampled (times the albedo), procedural patterns are baked over a tile of
/// whole pattern periods, so shading is one uniform, cheap lookup.
detail::Tex8 bake(const Scene& s, const Material& m, float& uv_scale) {
  uv_scale = 1.0f;
  if (m.texture >= 0 && m.texture < static_cast<int>(s.textures.size())) {
    const Texture& t = s.textures[m.texture];
    if (t.width > 0 && t.height > 0 && t.rgb.size() >= static_cast<std::size_t>(t.width) * t.height * 3) {
      cv::Mat src(t.height, t.width, CV_8UC3, const_cast<std::uint8_t*>(t.rgb.data())), dst;
      const int w = floor_pow2(t.width, 1024), h = floor_pow2(t.height, 1024);
      cv::resize(src, dst, cv::Size(w, h), 0, 0, cv::INTER_AREA);
      std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
      for (std::size_t i = 0; i < rgb.size(); ++i)
        rgb[i] = static_cast<std::uint8_t>(std::clamp(dst.data[i] * m.albedo[static_cast<int>(i % 3)], 0.0f, 255.0f));
      return detail::Tex8(w, h, std::move(rgb));
    }
  }
  if (m.pattern == Material::Pattern::Solid || m.texture >= 0) {
    std::vector<std::uint8_t> rgb(3);
    for (int c = 0; c < 3; ++c) rgb[c] = static_cast<std::uint8_t>(std::clamp(m.albedo[c] * 255.0f + 0.5f, 0.0f, 255.0f));
    return detail::Tex8(1, 1, std::move(rgb));
  }
  // Whole periods per tile: checker 2 cells, stripes/tiles 1; noise and wood 4 (their repeat is not noticeable).
  const int cells = m.pattern == Material::Pattern::Checker ? 2
                    : (m.pattern == Material::Pattern::Stripes || m.pattern == Material::Pattern::Tiles) ? 1 : 4;
  const int n = cells == 1 ? 128 : 256;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(n) * n * 3);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const Eigen::Vector3f c =
          detail::pattern_colour(m, (x + 0.5f) * cells / n, (y + 0.5f) * cells / n, 0.0f);
      for (int k = 0; k < 3; ++k)
        rgb[(static_cast<std::size_t>(y) * n + x) * 3 + k] = static_cast<std::uint8_t>(std::clamp(c[k] * 255.0f + 0.5f, 0.0f, 255.0f));
    }
  uv_scale = m.pattern_scale / static_cast<float>(cells);
  return detail::Tex8(n, n, std::move(rgb));
}

std::shared_ptr<const Renderer::Shading> build_shading(const RayScene& rs);

}  // namespace

namespace {
std::shared_ptr<const Renderer::Shading> build_shading(const RayScene& rs) {
  auto sh = std::make_shared<Renderer::Shading>();
  const Scene& s = rs.scene();
  std::vector<float> scale(s.materials.size(), 1.0f);
  for (std::size_t i = 0; i < s.materials.size(); ++i) sh->texs.push_back(bake(s, s.materials[i], scale[i]));
  if (sh->texs.empty()) {
    float unused;
    sh->texs.push_back(bake(s, Material{}, unused));
    scale.push_back(1.0f);
  }
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    const Mesh& m = s.meshes[i];
    sh->first_tri.push_back(static_cast<std::uint32_t>(sh->tris.size()));
    const bool has_uv = m.uvs.size() == m.positions.size() && !m.uvs.empty();
    const int tex = m.material >= 0 && m.material < static_cast<int>(s.materials.size()) ? m.material : 0;
    const float sc = scale[tex];
    const std::size_t nt = m.indices.size() / 3;
    for (std::size_t t = 0; t < nt; ++t) {
      const auto i0 = m.indices[3 * t], i1 = m.indices[3 * t + 1], i2 = m.indices[3 * t + 2];
      const Eigen::Vector3f c = (m.positions[i1] - m.positions[i0]).cross(m.positions[i2] - m.positions[i0]);
      const float wa = c.norm();
      const Eigen::Vector3f n = wa > 0 ? Eigen::Vector3f(c / wa) : Eigen::Vector3f(0, 1, 0);
      Renderer::Shading::Tri r{n.x(), n.y(), n.z(), sc, 0, 0, 0, 0, 0, 0, tex, has_uv ? 0 : 1};
      if (has_uv) {
        const Eigen::Vector2f t0 = m.uvs[i0] * sc, d1 = m.uvs[i1] * sc - t0, d2 = m.uvs[i2] * sc - t0;
        const float ua = std::abs(d1.x() * d2.y() - d1.y() * d2.x());
        if (wa > 1e-12f) r.foot = std::sqrt(ua / wa);
        r.u0 = t0.x(); r.v0 = t0.y(); r.du1 = d1.x(); r.dv1 = d1.y(); r.du2 = d2.x(); r.dv2 = d2.y();
      }
      sh->tris.push_back(r);
    }
  }
  return sh;
}

/// One Shading per RayScene, shared by every Renderer on it (baking costs
/// tens of ms per house; K pipelines must not pay it K times).
std::shared_ptr<const Renderer::Shading> shading_for(const RayScene& rs) {
  static std::mutex mu;
  static std::map<const RayScene*, std::weak_ptr<const Renderer::Shading>> cache;
  std::lock_guard<std::mutex> lock(mu);
  for (auto it = cache.begin(); it != cache.end();) it = it->second.expired() ? cache.erase(it) : std::next(it);
  // A live entry implies a live Renderer holding this RayScene, so the address cannot have been reused.
  if (auto it = cache.find(&rs); it != cache.end())
    if (auto sp = it->second.lock()) return sp;
  auto sp = build_shading(rs);
  cache[&rs] = sp;
  return sp;
}
}  // namespace

Renderer::Renderer(std::shared_ptr<const RayScene> scene, CameraConfig config)
    : scene_(std::move(scene)), config_(config) {
  if (!scene_) throw std::invalid_argument("Renderer: null RayScene");
  if (config_.width <= 0 || config_.height <= 0) throw std::invalid_argument("Renderer: image size must be positive");
  if (!(config_.hfov_deg > 0.0f && config_.hfov_deg < 180.0f))
    throw std::invalid_argument("Renderer: hfov must be in (0, 180) degrees");
  if (!(config_.max_depth > config_.min_depth) || config_.min_depth < 0.0f)
    throw std::invalid_argument("Renderer: depth range must satisfy 0 <= min_depth < max_depth");
  focal_ = 0.5f * static_cast<float>(config_.width) / std::tan(0.5f * config_.hfov_deg * kPi / 180.0f);
  if (config_.light_dir.norm() > 0) config_.light_dir.normalize();
  shading_ = shading_for(*scene_);
  // Camera-space inverse ray lengths do not depend on the pose: tabulate them once.
  auto len = std::make_shared<std::vector<float>>(static_cast<std::size_t>(config_.width) * config_.height);
  for (int y = 0; y < config_.height; ++y)
    for (int x = 0; x < config_.width; ++x) {
      const float cx = (x + 0.5f - 0.5f * config_.width) / focal_, cy = (y + 0.5f - 0.5f * config_.height) / focal_;
      (*len)[static_cast<std::size_t>(y) * config_.width + x] = 1.0f / std::sqrt(cx * cx + cy * cy + 1.0f);
    }
  ray_len_ = std::move(len);
}

Eigen::Vector3f Renderer::camera_position(const Pose& pose) const {
  return pose.position + Eigen::Vector3f(0.0f, config_.sensor_height, 0.0f);
}

namespace {
/// Camera-to-world rotation: yaw about +Y after pitch about the camera's x.
Eigen::Matrix3f camera_rotation(float yaw, float pitch_deg) {
  const Eigen::Matrix3f ry = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const Eigen::Matrix3f rx = Eigen::AngleAxisf(pitch_deg * kPi / 180.0f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  return ry * rx;
}

/// Visits every 4x2 tile as one traced 8-ray packet. The rays' camera-space z
/// is -1, so Embree's hit distance is the z-depth directly.
template <class OnPacket>
void trace_tiles(RTCScene scene, const Eigen::Vector3f& origin, const Eigen::Matrix3f& rot, int width, int height,
                 float focal, OnPacket&& on_packet) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const float cx = 0.5f * width, cy = 0.5f * height, inv_f = 1.0f / focal;
  alignas(32) int valid[8];
  alignas(32) RTCRayHit8 rh;
  int px[8], py[8];
  for (int ty = 0; ty < height; ty += 2)
    for (int tx = 0; tx < width; tx += 4) {
      for (int k = 0; k < 8; ++k) {
        px[k] = tx + (k & 3);
        py[k] = ty + (k >> 2);
        valid[k] = (px[k] < width && py[k] < height) ? -1 : 0;
        const Eigen::Vector3f d = rot * Eigen::Vector3f((px[k] + 0.5f - cx) * inv_f, -(py[k] + 0.5f - cy) * inv_f, -1.0f);
        rh.ray.org_x[k] = origin.x();
        rh.ray.org_y[k] = origin.y();
        rh.ray.org_z[k] = origin.z();
        rh.ray.dir_x[k] = d.x();
        rh.ray.dir_y[k] = d.y();
        rh.ray.dir_z[k] = d.z();
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = static_cast<unsigned>(k);
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect8(valid, scene, &ctx, &rh);
      on_packet(rh, valid, px, py);
    }
}
}  // namespace

RgbdFrame Renderer::render(const Pose& pose) const {
  RgbdFrame f;
  render(pose, f);
  return f;
}

void Renderer::render(const Pose& pose, RgbdFrame& out) const {
  const int w = config_.width, h = config_.height;
  out.width = w;
  out.height = h;
  out.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  out.depth.resize(static_cast<std::size_t>(w) * h);
  const Eigen::Vector3f org = camera_position(pose);
  const Eigen::Matrix3f rot = camera_rotation(pose.yaw, config_.pitch_deg);
  const Shading& sh = *shading_;
  const float* inv_len = ray_len_->data();
  const float inv_f = 1.0f / focal_;
  const float dmin = config_.min_depth, dmax = config_.max_depth;
  const bool zero = config_.zero_out_of_range;
  const Eigen::Vector3f L = config_.light_dir;
  const float amb = config_.ambient, dif = config_.diffuse, head = config_.headlight;

  trace_tiles(static_cast<RTCScene>(scene_->embree_scene()), org, rot, w, h, focal_,
              [&](const RTCRayHit8& rh, const int* valid, const int* px, const int* py) {
                // Fast path: the whole tile on one mesh (most tiles: walls, floors and furniture
                // faces are big quads). Mesh-level work is hoisted and one mip level serves the
                // tile, chosen from the larger footprint of two opposite corners.
                const unsigned g0 = rh.hit.geomID[0];
                bool uniform = g0 != RTC_INVALID_GEOMETRY_ID;
                for (int k = 0; k < 8 && uniform; ++k) uniform = valid[k] && rh.hit.geomID[k] == g0;
                if (uniform && !sh.tris[sh.first_tri[g0]].planar) {
                  const Shading::Tri* tris = &sh.tris[sh.first_tri[g0]];
                  auto footprint = [&](int k) {
                    const Shading::Tri& tr = tris[rh.hit.primID[k]];
                    const std::size_t pix = static_cast<std::size_t>(py[k]) * w + px[k];
                    const float dn = tr.nx * rh.ray.dir_x[k] + tr.ny * rh.ray.dir_y[k] + tr.nz * rh.ray.dir_z[k];
                    const float cosv = (dn > 0 ? dn : -dn) * inv_len[pix];
                    return rh.ray.tfar[k] / inv_len[pix] * inv_f * tr.foot / (cosv > 0.25f ? cosv : 0.25f);
                  };
                  const detail::Tex8::Level& lev =
                      sh.texs[tris[rh.hit.primID[0]].tex].level(std::max(footprint(0), footprint(7)));
                  unsigned last = RTC_INVALID_GEOMETRY_ID;
                  const Shading::Tri* trp = tris;
                  float nl = 0.0f;
                  for (int k = 0; k < 8; ++k) {
                    if (rh.hit.primID[k] != last) {  // neighbouring lanes mostly share a triangle
                      last = rh.hit.primID[k];
                      trp = &tris[last];
                      nl = trp->nx * L.x() + trp->ny * L.y() + trp->nz * L.z();
                    }
                    const Shading::Tri& tr = *trp;
                    const std::size_t pix = static_cast<std::size_t>(py[k]) * w + px[k];
                    const float t = rh.ray.tfar[k];
                    out.depth[pix] = (t < dmin || t > dmax) ? (zero ? 0.0f : std::clamp(t, dmin, dmax)) : t;
                    const float dn = tr.nx * rh.ray.dir_x[k] + tr.ny * rh.ray.dir_y[k] + tr.nz * rh.ray.dir_z[k];
                    const float cosv = (dn > 0 ? dn : -dn) * inv_len[pix];
                    const float ndl = dn > 0 ? -nl : nl;
                    const float bu = rh.hit.u[k], bv = rh.hit.v[k];
                    const std::uint8_t* c = detail::Tex8::fetch(lev, tr.u0 + bu * tr.du1 + bv * tr.du2,
                                                                tr.v0 + bu * tr.dv1 + bv * tr.dv2);
                    const int light = static_cast<int>((amb + dif * (ndl > 0.0f ? ndl : 0.0f) + head * cosv) * 256.0f);
                    const int r = (c[0] * light) >> 8, g = (c[1] * light) >> 8, b = (c[2] * light) >> 8;
                    std::uint8_t* rgb = &out.rgb[3 * pix];
                    rgb[0] = static_cast<std::uint8_t>(r > 255 ? 255 : r);
                    rgb[1] = static_cast<std::uint8_t>(g > 255 ? 255 : g);
                    rgb[2] = static_cast<std::uint8_t>(b > 255 ? 255 : b);
                  }
                  return;
                }
                for (int k = 0; k < 8; ++k) {
                  if (!valid[k]) continue;
                  const std::size_t pix = static_cast<std::size_t>(py[k]) * w + px[k];
                  std::uint8_t* rgb = &out.rgb[3 * pix];
                  const unsigned gid = rh.hit.geomID[k];
                  if (gid == RTC_INVALID_GEOMETRY_ID) {
                    out.depth[pix] = zero ? 0.0f : dmax;
                    rgb[0] = rgb[1] = rgb[2] = 0;
                    continue;
                  }
                  const float t = rh.ray.tfar[k];
                  out.depth[pix] = (t < dmin || t > dmax) ? (zero ? 0.0f : std::clamp(t, dmin, dmax)) : t;

                  const Shading::Tri& tr = sh.tris[sh.first_tri[gid] + rh.hit.primID[k]];
                  const float len = 1.0f / inv_len[pix];
                  const float dn = tr.nx * rh.ray.dir_x[k] + tr.ny * rh.ray.dir_y[k] + tr.nz * rh.ray.dir_z[k];
                  const float cosv = (dn > 0 ? dn : -dn) * inv_len[pix];
                  const float ndl = (dn > 0 ? -1.0f : 1.0f) * (tr.nx * L.x() + tr.ny * L.y() + tr.nz * L.z());
                  float u, v;
                  if (!tr.planar) {
                    const float bu = rh.hit.u[k], bv = rh.hit.v[k];
                    u = tr.u0 + bu * tr.du1 + bv * tr.du2;
                    v = tr.v0 + bu * tr.dv1 + bv * tr.dv2;
                  } else {
                    // No UVs: planar world UVs on the plane most facing the normal.
                    const float x = org.x() + t * rh.ray.dir_x[k], y = org.y() + t * rh.ray.dir_y[k],
                                z = org.z() + t * rh.ray.dir_z[k];
                    const float ax = std::abs(tr.nx), ay = std::abs(tr.ny), az = std::abs(tr.nz);
                    if (ay >= ax && ay >= az) { u = x; v = z; }
                    else if (ax >= az) { u = z; v = -y; }
                    else { u = x; v = -y; }
                    u *= tr.foot;
                    v *= tr.foot;
                  }
                  // Pixel footprint on the surface in texture UV units picks the mip level.
                  const float foot = t * len * inv_f * tr.foot / (cosv > 0.25f ? cosv : 0.25f);
                  const std::uint8_t* c = sh.texs[tr.tex].sample(u, v, foot);
                  // Fixed-point light (8.8): one float->int conversion per pixel, not three.
                  const int light = static_cast<int>((amb + dif * (ndl > 0.0f ? ndl : 0.0f) + head * cosv) * 256.0f);
                  const int r = (c[0] * light) >> 8, g = (c[1] * light) >> 8, b = (c[2] * light) >> 8;
                  rgb[0] = static_cast<std::uint8_t>(r > 255 ? 255 : r);
                  rgb[1] = static_cast<std::uint8_t>(g > 255 ? 255 : g);
                  rgb[2] = static_cast<std::uint8_t>(b > 255 ? 255 : b);
                }
              });
}

void Renderer::render_depth(const Pose& pose, std::vector<float>& depth) const {
  trace_primary(pose, depth);
  const float dmin = config_.min_depth, dmax = config_.max_depth;
  for (float& t : depth) {
    if (t >= dmin && t <= dmax) continue;
    t = config_.zero_out_of_range ? 0.0f : std::clamp(t, dmin, dmax);
  }
}

void Renderer::trace_primary(const Pose& pose, std::vector<float>& out) const {
  const int w = config_.width, h = config_.height;
  out.resize(static_cast<std::size_t>(w) * h);
  trace_tiles(static_cast<RTCScene>(scene_->embree_scene()), camera_position(pose),
              camera_rotation(pose.yaw, config_.pitch_deg), w, h, focal_,
              [&](const RTCRayHit8& rh, const int* valid, const int* px, const int* py) {
                for (int k = 0; k < 8; ++k)
                  if (valid[k]) out[static_cast<std::size_t>(py[k]) * w + px[k]] = rh.ray.tfar[k];
              });
}

Eigen::Vector3f Renderer::pixel_ray(const Pose& pose, float px, float py) const {
  const float cx = 0.5f * config_.width, cy = 0.5f * config_.height;
  return camera_rotation(pose.yaw, config_.pitch_deg) * Eigen::Vector3f((px - cx) / focal_, -(py - cy) / focal_, -1.0f);
}

bool Renderer::project(const Pose& pose, const Eigen::Vector3f& world, Eigen::Vector2f& pixel, float* z_depth) const {
  const Eigen::Vector3f c = camera_rotation(pose.yaw, config_.pitch_deg).transpose() * (world - camera_position(pose));
  if (c.z() >= 0.0f) return false;
  const float z = -c.z();
  pixel = Eigen::Vector2f(0.5f * config_.width + focal_ * c.x() / z, 0.5f * config_.height - focal_ * c.y() / z);
  if (z_depth) *z_depth = z;
  return true;
}

}  // namespace fn::sim
