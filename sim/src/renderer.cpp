// Renderer: primary rays in 8-wide Embree packets over 4x2 pixel tiles
// (coherent rays share BVH traversal; measured ~1.4x single rays on this
// machine), traced in batches of 64 packets, then shaded from per-mesh tables
// prepared once. On AVX2 machines a batch is shaded 8 lanes at a time in three
// passes (light, depth and level-0 texels; mip level and texel addresses; texel
// loads and colour), so each pass's dependent loads overlap across tiles. The
// scalar code is the fallback and the reference: both give the same bytes
// (FEUDALNAV_RENDER_SCALAR=1 forces it; test Render.SimdShadingMatchesScalar...
// checks it; the benchmark's FEUDALNAV_RENDER_DUMP writes frames to compare).
#include "feudalnav/sim/renderer.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "shading.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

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
    float u0, v0, du1, dv1, du2, dv2;  // baked-texture coordinates in level-0 texels: uv = uv0 + b1 * d1 + b2 * d2
    std::int32_t tex;  // index into texs
    std::int32_t planar;  // 1: no UVs; planar world UVs scaled by the material UV scale
  };
  std::vector<Tri> tris;
  std::vector<std::uint32_t> first_tri;  // per mesh: index of its first triangle in tris
  std::vector<detail::Tex8> texs;
  /// The same mip chains as flat tables, for per-lane lookups: per texture its
  /// first entry in level_rgb, level count, size0 and level 0's sides (level l's
  /// are max(1, side >> l)); per level its texels.
  std::vector<std::int32_t> tex_first_level, tex_levels;
  std::vector<float> tex_size0;
  std::vector<std::int32_t> tex_w0, tex_h0;
  std::vector<const std::uint8_t*> level_rgb;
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
        // In level-0 texels. The sides are powers of two, so this scaling is exact
        // and the texel found is the one the unscaled UVs would find.
        const float w0 = static_cast<float>(sh->texs[tex].levels[0].w), h0 = static_cast<float>(sh->texs[tex].levels[0].h);
        r.u0 = t0.x() * w0; r.v0 = t0.y() * h0; r.du1 = d1.x() * w0; r.dv1 = d1.y() * h0; r.du2 = d2.x() * w0; r.dv2 = d2.y() * h0;
      }
      sh->tris.push_back(r);
    }
  }
  for (const detail::Tex8& t : sh->texs) {
    sh->tex_first_level.push_back(static_cast<std::int32_t>(sh->level_rgb.size()));
    sh->tex_levels.push_back(static_cast<std::int32_t>(t.levels.size()));
    sh->tex_size0.push_back(t.size0);
    sh->tex_w0.push_back(t.levels[0].w);
    sh->tex_h0.push_back(t.levels[0].h);
    for (const detail::Tex8::Level& l : t.levels) sh->level_rgb.push_back(l.rgb.data());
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

constexpr int kTraceBatch = 64;  ///< packets traced before they are handed on (~45 KB of stack per render)

/// Visits every 4x2 tile as one traced 8-ray packet. The rays' camera-space z
/// is -1, so Embree's hit distance is the z-depth directly.
template <class OnBatch>
void trace_tiles(RTCScene scene, const Eigen::Vector3f& origin, const Eigen::Matrix3f& rot, int width, int height,
                 float focal, OnBatch&& on_batch) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const float cx = 0.5f * width, cy = 0.5f * height, inv_f = 1.0f / focal;
  // Packets are traced in batches and handed on after the whole batch: the
  // consumer then works through many independent packets back to back (their
  // latency chains overlap), and never reads a hit right after Embree wrote it.
  constexpr int kBatch = kTraceBatch;
  alignas(32) int valid_buf[kBatch][8];
  alignas(32) RTCRayHit8 rh_buf[kBatch];
  int px_buf[kBatch][8], py_buf[kBatch][8];
  int n = 0;
  for (int ty = 0; ty < height; ty += 2)
    for (int tx = 0; tx < width; tx += 4) {
      int* valid = valid_buf[n];
      RTCRayHit8& rh = rh_buf[n];
      int* px = px_buf[n];
      int* py = py_buf[n];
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
      if (++n == kBatch) {
        on_batch(rh_buf, valid_buf, px_buf, py_buf, n);
        n = 0;
      }
    }
  if (n > 0) on_batch(rh_buf, valid_buf, px_buf, py_buf, n);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define FN_RENDER_AVX2 1
/// What the AVX2 tile shader needs besides the packet.
struct TileCtx {
  const Renderer::Shading* sh;
  const float* inv_len;  // 1 / camera-space ray length per pixel
  std::uint8_t* rgb;     // frame, 3 bytes per pixel
  float* depth;
  int width;
  float inv_f;
  float dmin, dmax;
  bool zero;
  float amb, dif, head;
  float lx, ly, lz;
};

/// A fast-path tile between its passes: texture coordinates, light and the
/// mip footprint (pass 1), then texel offsets (pass 2), then colour (pass 3).
struct TilePrep {
  alignas(32) int x0[8];  // level-0 texel column and row
  alignas(32) int y0[8];
  alignas(32) int light[8];
  alignas(32) int offs[8];
  const detail::Tex8* tex;
  const std::uint8_t* texels;
  float footprint;  ///< the larger footprint of lanes 0 and 7 (opposite corners)
  std::size_t pix0;
};

/// An edge tile between its passes: per-lane texel addresses.
struct MixedPrep {
  alignas(32) int light[8];
  const std::uint8_t* lane[8];
  std::size_t pix0;
};

/// The fast path of render() for one packet, 8 lanes at once: a full 4x2 tile
/// whose 8 rays all hit one mesh (most tiles: walls, floors and furniture faces
/// are big quads). One mip level serves the tile, chosen from the larger
/// footprint of two opposite corners. Per-triangle records are broadcast and
/// blended when the tile lies on one or two triangles (a quad, or across its
/// diagonal), gathered otherwise.
/// Bit-identical to the scalar fast path: the same float operations in the same
/// order (no FMA contraction: this is compiled for AVX2 without FMA), and the
/// same integer light arithmetic. Returns false (nothing written) for any other
/// tile, which the scalar code then shades.
__attribute__((target("avx2"), always_inline)) inline bool shade_tile_avx2(const RTCRayHit8& rh, const int* valid, std::size_t pix0,
                                                     const TileCtx& c, TilePrep& p) {
  using Tri = Renderer::Shading::Tri;
  const __m256i ones = _mm256_set1_epi32(-1);
  const unsigned g0 = rh.hit.geomID[0];
  const __m256i geom = _mm256_load_si256(reinterpret_cast<const __m256i*>(rh.hit.geomID));
  const __m256i ok = _mm256_and_si256(_mm256_cmpeq_epi32(_mm256_load_si256(reinterpret_cast<const __m256i*>(valid)), ones),
                                      _mm256_cmpeq_epi32(geom, _mm256_set1_epi32(static_cast<int>(g0))));
  if (g0 == RTC_INVALID_GEOMETRY_ID || _mm256_movemask_ps(_mm256_castsi256_ps(ok)) != 0xFF) return false;
  const Renderer::Shading& sh = *c.sh;
  const Tri* tris = &sh.tris[sh.first_tri[g0]];
  if (tris[0].planar) return false;

  const __m256i prim = _mm256_load_si256(reinterpret_cast<const __m256i*>(rh.hit.primID));
  const unsigned pa = rh.hit.primID[0];
  const __m256i eqa = _mm256_cmpeq_epi32(prim, _mm256_set1_epi32(static_cast<int>(pa)));
  const unsigned ma = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(eqa)));
  unsigned pb = pa;
  bool two = true;
  if (ma != 0xFFu) {
    pb = rh.hit.primID[__builtin_ctz(~ma & 0xFFu)];
    const __m256i eqb = _mm256_cmpeq_epi32(prim, _mm256_set1_epi32(static_cast<int>(pb)));
    two = (ma | static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(eqb)))) == 0xFFu;
  }
  __m256 nx, ny, nz, foot, u0, v0, du1, dv1, du2, dv2, nl;
  const __m256 lx = _mm256_set1_ps(c.lx), ly = _mm256_set1_ps(c.ly), lz = _mm256_set1_ps(c.lz);
  if (ma == 0xFFu) {  // one triangle: broadcasts
    const Tri& A = tris[pa];
    nx = _mm256_set1_ps(A.nx); ny = _mm256_set1_ps(A.ny); nz = _mm256_set1_ps(A.nz); foot = _mm256_set1_ps(A.foot);
    u0 = _mm256_set1_ps(A.u0); v0 = _mm256_set1_ps(A.v0); du1 = _mm256_set1_ps(A.du1); dv1 = _mm256_set1_ps(A.dv1);
    du2 = _mm256_set1_ps(A.du2); dv2 = _mm256_set1_ps(A.dv2);
  } else if (two) {
    const Tri& A = tris[pa];
    const Tri& B = tris[pb];
    const __m256 sel = _mm256_castsi256_ps(eqa);  // lanes on triangle A
#define FN_PICK(f) _mm256_blendv_ps(_mm256_set1_ps(B.f), _mm256_set1_ps(A.f), sel)
    nx = FN_PICK(nx); ny = FN_PICK(ny); nz = FN_PICK(nz); foot = FN_PICK(foot);
    u0 = FN_PICK(u0); v0 = FN_PICK(v0); du1 = FN_PICK(du1); dv1 = FN_PICK(dv1); du2 = FN_PICK(du2); dv2 = FN_PICK(dv2);
#undef FN_PICK
  } else {
    static_assert(sizeof(Tri) == 12 * sizeof(float), "Tri is 12 floats");
    const float* base = reinterpret_cast<const float*>(tris);
    const __m256i rec = _mm256_mullo_epi32(prim, _mm256_set1_epi32(12));
#define FN_GATHER(f) _mm256_i32gather_ps(base + offsetof(Tri, f) / sizeof(float), rec, 4)
    nx = FN_GATHER(nx); ny = FN_GATHER(ny); nz = FN_GATHER(nz); foot = FN_GATHER(foot);
    u0 = FN_GATHER(u0); v0 = FN_GATHER(v0); du1 = FN_GATHER(du1); dv1 = FN_GATHER(dv1); du2 = FN_GATHER(du2);
    dv2 = FN_GATHER(dv2);
#undef FN_GATHER
  }
  nl = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, lx), _mm256_mul_ps(ny, ly)), _mm256_mul_ps(nz, lz));

  // Depth: the same range rule as the scalar path.
  const __m256 t = _mm256_load_ps(rh.ray.tfar);
  const __m256 vmin = _mm256_set1_ps(c.dmin), vmax = _mm256_set1_ps(c.dmax);
  __m256 d;
  if (c.zero) {
    const __m256 in = _mm256_and_ps(_mm256_cmp_ps(t, vmin, _CMP_GE_OQ), _mm256_cmp_ps(t, vmax, _CMP_LE_OQ));
    d = _mm256_and_ps(t, in);
  } else {
    d = _mm256_min_ps(_mm256_max_ps(t, vmin), vmax);
  }
  float* dp = c.depth + pix0;
  _mm_storeu_ps(dp, _mm256_castps256_ps128(d));
  _mm_storeu_ps(dp + c.width, _mm256_extractf128_ps(d, 1));

  // Lighting, and the pixel footprint in texture UV units for the mip level.
  const __m256 dx = _mm256_load_ps(rh.ray.dir_x), dy = _mm256_load_ps(rh.ray.dir_y), dz = _mm256_load_ps(rh.ray.dir_z);
  const __m256 dn = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, dx), _mm256_mul_ps(ny, dy)), _mm256_mul_ps(nz, dz));
  const __m256 il = _mm256_set_m128(_mm_loadu_ps(c.inv_len + pix0 + c.width), _mm_loadu_ps(c.inv_len + pix0));
  const __m256 sign = _mm256_set1_ps(-0.0f);
  const __m256 cosv = _mm256_mul_ps(_mm256_andnot_ps(sign, dn), il);
  const __m256 fp = _mm256_div_ps(
      _mm256_mul_ps(_mm256_mul_ps(_mm256_div_ps(t, il), _mm256_set1_ps(c.inv_f)), foot),
      _mm256_max_ps(cosv, _mm256_set1_ps(0.25f)));
  alignas(32) float fps[8];
  _mm256_store_ps(fps, fp);
  p.footprint = std::max(fps[0], fps[7]);
  p.tex = &sh.texs[tris[pa].tex];

  const __m256 zero = _mm256_setzero_ps();
  const __m256 ndl = _mm256_xor_ps(nl, _mm256_and_ps(_mm256_cmp_ps(dn, zero, _CMP_GT_OQ), sign));
  const __m256 lit = _mm256_add_ps(
      _mm256_add_ps(_mm256_set1_ps(c.amb), _mm256_mul_ps(_mm256_set1_ps(c.dif), _mm256_max_ps(ndl, zero))),
      _mm256_mul_ps(_mm256_set1_ps(c.head), cosv));
  __m256i light = _mm256_cvttps_epi32(_mm256_mul_ps(lit, _mm256_set1_ps(256.0f)));
  light = _mm256_min_epi32(_mm256_max_epi32(light, _mm256_setzero_si256()), _mm256_set1_epi32(16383));

  // The level-0 texel; pass 2 shifts it to the tile's level once that is known.
  const __m256 bu = _mm256_load_ps(rh.hit.u), bv = _mm256_load_ps(rh.hit.v);
  const __m256 u = _mm256_add_ps(_mm256_add_ps(u0, _mm256_mul_ps(bu, du1)), _mm256_mul_ps(bv, du2));
  const __m256 v = _mm256_add_ps(_mm256_add_ps(v0, _mm256_mul_ps(bu, dv1)), _mm256_mul_ps(bv, dv2));
  _mm256_store_si256(reinterpret_cast<__m256i*>(p.x0), _mm256_cvttps_epi32(_mm256_floor_ps(u)));
  _mm256_store_si256(reinterpret_cast<__m256i*>(p.y0), _mm256_cvttps_epi32(_mm256_floor_ps(v)));
  _mm256_store_si256(reinterpret_cast<__m256i*>(p.light), light);
  p.pix0 = pix0;
  return true;
}

/// Pass 2 of a fast-path tile: the tile's mip level and the nearest texel of
/// each lane. A pass of its own because the level lookup is a chain of
/// dependent loads: run over a whole batch, the chains of many tiles overlap.
__attribute__((target("avx2"), always_inline)) inline void address_tile_avx2(TilePrep& p) {
  const int li = p.tex->level_index(p.footprint);
  const detail::Tex8::Level& lev = p.tex->levels[li];
  const __m128i sh = _mm_cvtsi32_si128(li);
  const __m256i x = _mm256_and_si256(_mm256_sra_epi32(_mm256_load_si256(reinterpret_cast<const __m256i*>(p.x0)), sh),
                                     _mm256_set1_epi32(lev.w - 1));
  const __m256i y = _mm256_and_si256(_mm256_sra_epi32(_mm256_load_si256(reinterpret_cast<const __m256i*>(p.y0)), sh),
                                     _mm256_set1_epi32(lev.h - 1));
  const __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(y, _mm256_set1_epi32(lev.w)), x);
  const __m256i off = _mm256_add_epi32(idx, _mm256_add_epi32(idx, idx));  // 3 bytes per texel
  // 4-byte loads at 3-byte texels: every level has one byte of padding at its end.
  _mm256_store_si256(reinterpret_cast<__m256i*>(p.offs), off);
  p.texels = lev.rgb.data();
}

/// Colour of 8 lanes: (texel * light) >> 8 per channel, saturated to 255, as
/// mulhi((c << 7), (light << 1)); written as two rows of 4 RGB pixels.
__attribute__((target("avx2"), always_inline)) inline void store_tile_rgb(__m256i texel, __m256i light, std::uint8_t* o0,
                                                           std::size_t row_bytes) {
  const __m256i lw = _mm256_slli_epi32(light, 1);
  const __m256i lw2 = _mm256_or_si256(lw, _mm256_slli_epi32(lw, 16));  // light in both words of each dword
  const __m256i l0 = _mm256_permutevar8x32_epi32(lw2, _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3));
  const __m256i l1 = _mm256_permutevar8x32_epi32(lw2, _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7));
  const __m256i c0 = _mm256_slli_epi16(_mm256_cvtepu8_epi16(_mm256_castsi256_si128(texel)), 7);
  const __m256i c1 = _mm256_slli_epi16(_mm256_cvtepu8_epi16(_mm256_extracti128_si256(texel, 1)), 7);
  const __m256i r0 = _mm256_mulhi_epu16(c0, l0), r1 = _mm256_mulhi_epu16(c1, l1);
  // packus interleaves 128-bit lanes: [row0 px01, row1 px01 | row0 px23, row1 px23].
  const __m256i packed = _mm256_permute4x64_epi64(_mm256_packus_epi16(r0, r1), _MM_SHUFFLE(3, 1, 2, 0));
  const __m256i rgb = _mm256_shuffle_epi8(
      packed, _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0, 1, 2, 4, 5, 6, 8, 9, 10, 12,
                               13, 14, -1, -1, -1, -1));
  const __m128i row0 = _mm256_castsi256_si128(rgb), row1 = _mm256_extracti128_si256(rgb, 1);
  std::uint8_t* o1 = o0 + row_bytes;
  _mm_storel_epi64(reinterpret_cast<__m128i*>(o0), row0);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(o1), row1);
  const int w0 = _mm_extract_epi32(row0, 2), w1 = _mm_extract_epi32(row1, 2);
  std::memcpy(o0 + 8, &w0, 4);
  std::memcpy(o1 + 8, &w1, 4);
}

/// Second pass of a fast-path tile: the texel loads and the colour. Run over a
/// whole batch after its first passes, so the loads of many tiles are in flight.
__attribute__((target("avx2"), always_inline)) inline void shade_tile_finish(const TilePrep& p, const TileCtx& c) {
  const std::uint8_t* tb = p.texels;
  auto ld = [tb](int o) {
    int vv;
    std::memcpy(&vv, tb + o, 4);
    return vv;
  };
  // Eight scalar loads, not vpgatherdd: measured as fast or faster on this Zen core.
  const __m128i t_lo = _mm_setr_epi32(ld(p.offs[0]), ld(p.offs[1]), ld(p.offs[2]), ld(p.offs[3]));
  const __m128i t_hi = _mm_setr_epi32(ld(p.offs[4]), ld(p.offs[5]), ld(p.offs[6]), ld(p.offs[7]));
  store_tile_rgb(_mm256_set_m128i(t_hi, t_lo), _mm256_load_si256(reinterpret_cast<const __m256i*>(p.light)),
                 c.rgb + 3 * p.pix0, 3 * static_cast<std::size_t>(c.width));
}

/// The scalar general path of render() for a full tile whose lanes hit several
/// meshes (object edges) or nothing, 8 lanes at once: per-lane triangle records,
/// mip level (from each pixel's own footprint) and texture, all gathered.
/// Bit-identical to the scalar general path (same operations in the same order).
/// Returns false (nothing written) for a partial tile or a mesh without UVs.
__attribute__((target("avx2"))) bool shade_mixed_avx2(const RTCRayHit8& rh, const int* valid, std::size_t pix0,
                                                      const TileCtx& c, MixedPrep& p) {
  using Tri = Renderer::Shading::Tri;
  const Renderer::Shading& sh = *c.sh;
  const __m256i ones = _mm256_set1_epi32(-1);
  if (_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(
          _mm256_load_si256(reinterpret_cast<const __m256i*>(valid)), ones))) != 0xFF)
    return false;
  const __m256i geom = _mm256_load_si256(reinterpret_cast<const __m256i*>(rh.hit.geomID));
  const __m256i hit = _mm256_xor_si256(_mm256_cmpeq_epi32(geom, _mm256_set1_epi32(-1)), ones);  // RTC_INVALID = ~0
  const __m256i prim = _mm256_load_si256(reinterpret_cast<const __m256i*>(rh.hit.primID));
  const __m256 hitf = _mm256_castsi256_ps(hit);
  __m256 nx, ny, nz, foot, u0, v0, du1, dv1, du2, dv2, size0;
  __m256i nlev, first_level, w0, h0;
  // Most such tiles (3 in 4) lie on exactly two triangles (an object's edge
  // over what is behind it): their records are two broadcasts and a blend.
  // Three or more triangles, or misses, load each lane's record.
  const __m256i eqa = _mm256_and_si256(_mm256_cmpeq_epi32(geom, _mm256_set1_epi32(static_cast<int>(rh.hit.geomID[0]))),
                                       _mm256_cmpeq_epi32(prim, _mm256_set1_epi32(static_cast<int>(rh.hit.primID[0]))));
  const unsigned ma = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(eqa)));
  const int kb = ma == 0xFFu ? 0 : __builtin_ctz(~ma & 0xFFu);
  const __m256i eqb = _mm256_and_si256(_mm256_cmpeq_epi32(geom, _mm256_set1_epi32(static_cast<int>(rh.hit.geomID[kb]))),
                                       _mm256_cmpeq_epi32(prim, _mm256_set1_epi32(static_cast<int>(rh.hit.primID[kb]))));
  const bool all_hit = _mm256_movemask_ps(hitf) == 0xFF;
  if (all_hit && (ma | static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(eqb)))) == 0xFFu) {
    const Tri& A = sh.tris[sh.first_tri[rh.hit.geomID[0]] + rh.hit.primID[0]];
    const Tri& B = sh.tris[sh.first_tri[rh.hit.geomID[kb]] + rh.hit.primID[kb]];
    if (A.planar || B.planar) return false;
    const __m256 sel = _mm256_castsi256_ps(eqa);  // lanes on triangle A
#define FN_PICK(f) _mm256_blendv_ps(_mm256_set1_ps(B.f), _mm256_set1_ps(A.f), sel)
    nx = FN_PICK(nx); ny = FN_PICK(ny); nz = FN_PICK(nz); foot = FN_PICK(foot);
    u0 = FN_PICK(u0); v0 = FN_PICK(v0); du1 = FN_PICK(du1); dv1 = FN_PICK(dv1); du2 = FN_PICK(du2); dv2 = FN_PICK(dv2);
#undef FN_PICK
    size0 = _mm256_blendv_ps(_mm256_set1_ps(sh.tex_size0[B.tex]), _mm256_set1_ps(sh.tex_size0[A.tex]), sel);
#define FN_PICKI(t) _mm256_blendv_epi8(_mm256_set1_epi32(t[B.tex]), _mm256_set1_epi32(t[A.tex]), eqa)
    nlev = FN_PICKI(sh.tex_levels);
    first_level = FN_PICKI(sh.tex_first_level);
    w0 = FN_PICKI(sh.tex_w0);
    h0 = FN_PICKI(sh.tex_h0);
#undef FN_PICKI
  } else {
    // Per-lane records, loaded whole and transposed: cheaper than a gather per field.
    // A miss reads an all-zero record; its light is masked to 0 below, so it comes out black.
    static const Tri kNoTri{};
    const float* rec[8];
    for (int k = 0; k < 8; ++k) {
      const unsigned g = rh.hit.geomID[k];
      rec[k] = reinterpret_cast<const float*>(g == RTC_INVALID_GEOMETRY_ID ? &kNoTri : &sh.tris[sh.first_tri[g] + rh.hit.primID[k]]);
    }
    static_assert(sizeof(Tri) == 12 * sizeof(float) && offsetof(Tri, du2) == 8 * sizeof(float), "Tri layout");
    // Fields 0-7 (nx ny nz foot u0 v0 du1 dv1): an 8x8 transpose.
    const __m256 t0 = _mm256_unpacklo_ps(_mm256_loadu_ps(rec[0]), _mm256_loadu_ps(rec[1]));
    const __m256 t1 = _mm256_unpackhi_ps(_mm256_loadu_ps(rec[0]), _mm256_loadu_ps(rec[1]));
    const __m256 t2 = _mm256_unpacklo_ps(_mm256_loadu_ps(rec[2]), _mm256_loadu_ps(rec[3]));
    const __m256 t3 = _mm256_unpackhi_ps(_mm256_loadu_ps(rec[2]), _mm256_loadu_ps(rec[3]));
    const __m256 t4 = _mm256_unpacklo_ps(_mm256_loadu_ps(rec[4]), _mm256_loadu_ps(rec[5]));
    const __m256 t5 = _mm256_unpackhi_ps(_mm256_loadu_ps(rec[4]), _mm256_loadu_ps(rec[5]));
    const __m256 t6 = _mm256_unpacklo_ps(_mm256_loadu_ps(rec[6]), _mm256_loadu_ps(rec[7]));
    const __m256 t7 = _mm256_unpackhi_ps(_mm256_loadu_ps(rec[6]), _mm256_loadu_ps(rec[7]));
    const __m256 s0 = _mm256_shuffle_ps(t0, t2, 0x44), s1 = _mm256_shuffle_ps(t0, t2, 0xEE);
    const __m256 s2 = _mm256_shuffle_ps(t1, t3, 0x44), s3 = _mm256_shuffle_ps(t1, t3, 0xEE);
    const __m256 s4 = _mm256_shuffle_ps(t4, t6, 0x44), s5 = _mm256_shuffle_ps(t4, t6, 0xEE);
    const __m256 s6 = _mm256_shuffle_ps(t5, t7, 0x44), s7 = _mm256_shuffle_ps(t5, t7, 0xEE);
    nx = _mm256_permute2f128_ps(s0, s4, 0x20); ny = _mm256_permute2f128_ps(s1, s5, 0x20);
    nz = _mm256_permute2f128_ps(s2, s6, 0x20); foot = _mm256_permute2f128_ps(s3, s7, 0x20);
    u0 = _mm256_permute2f128_ps(s0, s4, 0x31); v0 = _mm256_permute2f128_ps(s1, s5, 0x31);
    du1 = _mm256_permute2f128_ps(s2, s6, 0x31); dv1 = _mm256_permute2f128_ps(s3, s7, 0x31);
    // Fields 8-11 (du2 dv2 tex planar): lanes k and k + 4 share a register, then a 4x4 transpose.
    const __m256 m0 = _mm256_set_m128(_mm_loadu_ps(rec[4] + 8), _mm_loadu_ps(rec[0] + 8));
    const __m256 m1 = _mm256_set_m128(_mm_loadu_ps(rec[5] + 8), _mm_loadu_ps(rec[1] + 8));
    const __m256 m2 = _mm256_set_m128(_mm_loadu_ps(rec[6] + 8), _mm_loadu_ps(rec[2] + 8));
    const __m256 m3 = _mm256_set_m128(_mm_loadu_ps(rec[7] + 8), _mm_loadu_ps(rec[3] + 8));
    const __m256 a0 = _mm256_unpacklo_ps(m0, m1), a1 = _mm256_unpackhi_ps(m0, m1);
    const __m256 a2 = _mm256_unpacklo_ps(m2, m3), a3 = _mm256_unpackhi_ps(m2, m3);
    du2 = _mm256_shuffle_ps(a0, a2, 0x44);
    dv2 = _mm256_shuffle_ps(a0, a2, 0xEE);
    const __m256i tex = _mm256_castps_si256(_mm256_shuffle_ps(a1, a3, 0x44));
    const __m256i planar = _mm256_castps_si256(_mm256_shuffle_ps(a1, a3, 0xEE));
    if (!_mm256_testz_si256(planar, planar)) return false;
    size0 = _mm256_i32gather_ps(sh.tex_size0.data(), tex, 4);
    nlev = _mm256_i32gather_epi32(sh.tex_levels.data(), tex, 4);
    first_level = _mm256_i32gather_epi32(sh.tex_first_level.data(), tex, 4);
    w0 = _mm256_i32gather_epi32(sh.tex_w0.data(), tex, 4);
    h0 = _mm256_i32gather_epi32(sh.tex_h0.data(), tex, 4);
  }

  // Depth: misses read max_depth (or 0).
  const __m256 t = _mm256_load_ps(rh.ray.tfar);
  const __m256 vmin = _mm256_set1_ps(c.dmin), vmax = _mm256_set1_ps(c.dmax);
  __m256 d;
  if (c.zero) {
    const __m256 in = _mm256_and_ps(_mm256_cmp_ps(t, vmin, _CMP_GE_OQ), _mm256_cmp_ps(t, vmax, _CMP_LE_OQ));
    d = _mm256_and_ps(_mm256_and_ps(t, in), hitf);
  } else {
    d = _mm256_blendv_ps(vmax, _mm256_min_ps(_mm256_max_ps(t, vmin), vmax), hitf);
  }
  float* dp = c.depth + pix0;
  _mm_storeu_ps(dp, _mm256_castps256_ps128(d));
  _mm_storeu_ps(dp + c.width, _mm256_extractf128_ps(d, 1));

  const __m256 dx = _mm256_load_ps(rh.ray.dir_x), dy = _mm256_load_ps(rh.ray.dir_y), dz = _mm256_load_ps(rh.ray.dir_z);
  const __m256 il = _mm256_set_m128(_mm_loadu_ps(c.inv_len + pix0 + c.width), _mm_loadu_ps(c.inv_len + pix0));
  const __m256 len = _mm256_div_ps(_mm256_set1_ps(1.0f), il);
  const __m256 dn = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, dx), _mm256_mul_ps(ny, dy)), _mm256_mul_ps(nz, dz));
  const __m256 sign = _mm256_set1_ps(-0.0f);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 cosv = _mm256_mul_ps(_mm256_andnot_ps(sign, dn), il);
  const __m256 nl = _mm256_add_ps(
      _mm256_add_ps(_mm256_mul_ps(nx, _mm256_set1_ps(c.lx)), _mm256_mul_ps(ny, _mm256_set1_ps(c.ly))),
      _mm256_mul_ps(nz, _mm256_set1_ps(c.lz)));
  const __m256 ndl = _mm256_xor_ps(nl, _mm256_and_ps(_mm256_cmp_ps(dn, zero, _CMP_GT_OQ), sign));
  const __m256 lit = _mm256_add_ps(
      _mm256_add_ps(_mm256_set1_ps(c.amb), _mm256_mul_ps(_mm256_set1_ps(c.dif), _mm256_max_ps(ndl, zero))),
      _mm256_mul_ps(_mm256_set1_ps(c.head), cosv));
  __m256i light = _mm256_cvttps_epi32(_mm256_mul_ps(lit, _mm256_set1_ps(256.0f)));
  light = _mm256_and_si256(_mm256_min_epi32(_mm256_max_epi32(light, _mm256_setzero_si256()), _mm256_set1_epi32(16383)), hit);

  // Per-lane mip level: floor(log2(footprint * size0)), as Tex8::level.
  const __m256 fp = _mm256_div_ps(
      _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(t, len), _mm256_set1_ps(c.inv_f)), foot),
      _mm256_max_ps(cosv, _mm256_set1_ps(0.25f)));
  const __m256 texels = _mm256_mul_ps(fp, size0);
  const __m256i e = _mm256_sub_epi32(
      _mm256_and_si256(_mm256_srli_epi32(_mm256_castps_si256(texels), 23), _mm256_set1_epi32(255)), _mm256_set1_epi32(127));
  const __m256i li = _mm256_and_si256(_mm256_min_epi32(e, _mm256_sub_epi32(nlev, _mm256_set1_epi32(1))),
                                      _mm256_castps_si256(_mm256_cmp_ps(texels, _mm256_set1_ps(1.0f), _CMP_GT_OQ)));
  const __m256i lvl = _mm256_add_epi32(first_level, li);
  // The level's sides, as Tex8 halves them: max(1, side0 >> level).
  const __m256i one = _mm256_set1_epi32(1);
  const __m256i lw = _mm256_max_epi32(_mm256_srav_epi32(w0, li), one), lh = _mm256_max_epi32(_mm256_srav_epi32(h0, li), one);

  const __m256 bu = _mm256_load_ps(rh.hit.u), bv = _mm256_load_ps(rh.hit.v);
  const __m256 u = _mm256_add_ps(_mm256_add_ps(u0, _mm256_mul_ps(bu, du1)), _mm256_mul_ps(bv, du2));
  const __m256 v = _mm256_add_ps(_mm256_add_ps(v0, _mm256_mul_ps(bu, dv1)), _mm256_mul_ps(bv, dv2));
  // Level-0 texel shifted to each lane's level (see Tex8::fetch_scaled).
  const __m256i x = _mm256_and_si256(_mm256_srav_epi32(_mm256_cvttps_epi32(_mm256_floor_ps(u)), li),
                                     _mm256_sub_epi32(lw, _mm256_set1_epi32(1)));
  const __m256i y = _mm256_and_si256(_mm256_srav_epi32(_mm256_cvttps_epi32(_mm256_floor_ps(v)), li),
                                     _mm256_sub_epi32(lh, _mm256_set1_epi32(1)));
  const __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(y, lw), x);
  const __m256i off = _mm256_add_epi32(idx, _mm256_add_epi32(idx, idx));
  alignas(32) int offs[8], lvls[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(offs), off);
  _mm256_store_si256(reinterpret_cast<__m256i*>(lvls), lvl);
  for (int k = 0; k < 8; ++k) p.lane[k] = sh.level_rgb[lvls[k]] + offs[k];  // misses: any texel, light 0
  _mm256_store_si256(reinterpret_cast<__m256i*>(p.light), light);
  p.pix0 = pix0;
  return true;
}

/// Second pass of a mixed tile, as shade_tile_finish.
__attribute__((target("avx2"))) inline void shade_mixed_finish(const MixedPrep& p, const TileCtx& c) {
  auto ld = [&p](int k) {
    int vv;
    std::memcpy(&vv, p.lane[k], 4);
    return vv;
  };
  const __m128i t_lo = _mm_setr_epi32(ld(0), ld(1), ld(2), ld(3));
  const __m128i t_hi = _mm_setr_epi32(ld(4), ld(5), ld(6), ld(7));
  store_tile_rgb(_mm256_set_m128i(t_hi, t_lo), _mm256_load_si256(reinterpret_cast<const __m256i*>(p.light)),
                 c.rgb + 3 * p.pix0, 3 * static_cast<std::size_t>(c.width));
}

/// Shades one traced batch in passes over all its tiles: light, depth and the
/// level-0 texels (edge tiles: up to their texel addresses); then the one-surface
/// tiles' mip levels and texel addresses; then every tile's texel loads and
/// colour. Each pass's dependent loads are then in flight for many tiles at
/// once. Tiles neither AVX2 path takes go to `scalar`.
template <class Scalar>
__attribute__((target("avx2"))) void shade_batch_avx2(const RTCRayHit8* rh, const int (*valid)[8], const int (*px)[8],
                                                      const int (*py)[8], int n, const TileCtx& ctx, Scalar& scalar) {
  const TileCtx c = ctx;  // a local copy: the stores below cannot alias it, so its fields stay in registers
  TilePrep prep[kTraceBatch];
  MixedPrep mprep[kTraceBatch];
  int np = 0, nm = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t pix0 = static_cast<std::size_t>(py[i][0]) * c.width + px[i][0];
    if (shade_tile_avx2(rh[i], valid[i], pix0, c, prep[np]))
      ++np;
    else if (shade_mixed_avx2(rh[i], valid[i], pix0, c, mprep[nm]))
      ++nm;
    else {
      scalar(rh[i], valid[i], px[i], py[i]);
    }
  }
  for (int j = 0; j < np; ++j) address_tile_avx2(prep[j]);
  for (int j = 0; j < np; ++j) shade_tile_finish(prep[j], c);
  for (int j = 0; j < nm; ++j) shade_mixed_finish(mprep[j], c);
}

/// FEUDALNAV_RENDER_SCALAR=1 forces the scalar paths (to check that the AVX2
/// ones give the same bytes). Read at every render, so one process can compare both.
bool use_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  if (!has) return false;
  const char* scalar = std::getenv("FEUDALNAV_RENDER_SCALAR");
  return !(scalar && *scalar && std::strcmp(scalar, "0") != 0);
}
#endif
}  // namespace

RgbdFrame Renderer::render(const Pose& pose) const {
  RgbdFrame f;
  render(pose, f);
  return f;
}

void Renderer::render(const Pose& pose, RgbdFrame& out) const {
  out.width = config_.width;
  out.height = config_.height;
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  out.depth.resize(static_cast<std::size_t>(out.width) * out.height);
  render(pose, out.rgb.data(), out.depth.data());
}

void Renderer::render(const Pose& pose, std::uint8_t* rgb_out, float* depth_out) const {
  const int w = config_.width, h = config_.height;
  const Eigen::Vector3f org = camera_position(pose);
  const Eigen::Matrix3f rot = camera_rotation(pose.yaw, config_.pitch_deg);
  const Shading& sh = *shading_;
  const float* inv_len = ray_len_->data();
  const float inv_f = 1.0f / focal_;
  const float dmin = config_.min_depth, dmax = config_.max_depth;
  const bool zero = config_.zero_out_of_range;
  const Eigen::Vector3f L = config_.light_dir;
  const float amb = config_.ambient, dif = config_.diffuse, head = config_.headlight;
#ifdef FN_RENDER_AVX2
  const bool avx2 = use_avx2();
  const TileCtx tctx{&sh, inv_len, rgb_out, depth_out, w, inv_f, dmin, dmax, zero,
                     amb, dif, head, L.x(), L.y(), L.z()};
#endif

  // The scalar shader (tiles the AVX2 paths do not take, or every tile without
  // AVX2), out of line so the dispatch below stays small enough to inline.
  auto scalar = [&](const RTCRayHit8& rh, const int* valid, const int* px, const int* py) __attribute__((noinline)) {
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
                  const detail::Tex8& tex = sh.texs[tris[rh.hit.primID[0]].tex];
                  const int li = tex.level_index(std::max(footprint(0), footprint(7)));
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
                    depth_out[pix] = (t < dmin || t > dmax) ? (zero ? 0.0f : std::clamp(t, dmin, dmax)) : t;
                    const float dn = tr.nx * rh.ray.dir_x[k] + tr.ny * rh.ray.dir_y[k] + tr.nz * rh.ray.dir_z[k];
                    const float cosv = (dn > 0 ? dn : -dn) * inv_len[pix];
                    const float ndl = dn > 0 ? -nl : nl;
                    const float bu = rh.hit.u[k], bv = rh.hit.v[k];
                    const std::uint8_t* c = tex.fetch_scaled(li, tr.u0 + bu * tr.du1 + bv * tr.du2,
                                                             tr.v0 + bu * tr.dv1 + bv * tr.dv2);
                    const int light = static_cast<int>((amb + dif * (ndl > 0.0f ? ndl : 0.0f) + head * cosv) * 256.0f);
                    const int r = (c[0] * light) >> 8, g = (c[1] * light) >> 8, b = (c[2] * light) >> 8;
                    std::uint8_t* rgb = &rgb_out[3 * pix];
                    rgb[0] = static_cast<std::uint8_t>(r > 255 ? 255 : r);
                    rgb[1] = static_cast<std::uint8_t>(g > 255 ? 255 : g);
                    rgb[2] = static_cast<std::uint8_t>(b > 255 ? 255 : b);
                  }
                  return;
                }
                for (int k = 0; k < 8; ++k) {
                  if (!valid[k]) continue;
                  const std::size_t pix = static_cast<std::size_t>(py[k]) * w + px[k];
                  std::uint8_t* rgb = &rgb_out[3 * pix];
                  const unsigned gid = rh.hit.geomID[k];
                  if (gid == RTC_INVALID_GEOMETRY_ID) {
                    depth_out[pix] = zero ? 0.0f : dmax;
                    rgb[0] = rgb[1] = rgb[2] = 0;
                    continue;
                  }
                  const float t = rh.ray.tfar[k];
                  depth_out[pix] = (t < dmin || t > dmax) ? (zero ? 0.0f : std::clamp(t, dmin, dmax)) : t;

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
                  const detail::Tex8& tex = sh.texs[tr.tex];
                  const std::uint8_t* c = tr.planar ? tex.sample(u, v, foot) : tex.fetch_scaled(tex.level_index(foot), u, v);
                  // Fixed-point light (8.8): one float->int conversion per pixel, not three.
                  const int light = static_cast<int>((amb + dif * (ndl > 0.0f ? ndl : 0.0f) + head * cosv) * 256.0f);
                  const int r = (c[0] * light) >> 8, g = (c[1] * light) >> 8, b = (c[2] * light) >> 8;
                  rgb[0] = static_cast<std::uint8_t>(r > 255 ? 255 : r);
                  rgb[1] = static_cast<std::uint8_t>(g > 255 ? 255 : g);
                  rgb[2] = static_cast<std::uint8_t>(b > 255 ? 255 : b);
                }
  };
  trace_tiles(static_cast<RTCScene>(scene_->embree_scene()), org, rot, w, h, focal_,
              [&](const RTCRayHit8* rh, const int (*valid)[8], const int (*px)[8], const int (*py)[8], int n) {
#ifdef FN_RENDER_AVX2
                if (avx2) {
                  shade_batch_avx2(rh, valid, px, py, n, tctx, scalar);
                  return;
                }
#endif
                for (int i = 0; i < n; ++i) scalar(rh[i], valid[i], px[i], py[i]);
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
              [&](const RTCRayHit8* rhs, const int (*valids)[8], const int (*pxs)[8], const int (*pys)[8], int n) {
               for (int i = 0; i < n; ++i) {
                const RTCRayHit8& rh = rhs[i];
                const int* valid = valids[i];
                const int* px = pxs[i];
                const int* py = pys[i];
                // A full tile is two rows of 4 distances: two 16-byte copies.
                if ((valid[0] & valid[1] & valid[2] & valid[3] & valid[4] & valid[5] & valid[6] & valid[7]) == -1) {
                  float* o = &out[static_cast<std::size_t>(py[0]) * w + px[0]];
                  std::memcpy(o, rh.ray.tfar, 4 * sizeof(float));
                  std::memcpy(o + w, rh.ray.tfar + 4, 4 * sizeof(float));
                  continue;
                }
                for (int k = 0; k < 8; ++k)
                  if (valid[k]) out[static_cast<std::size_t>(py[k]) * w + px[k]] = rh.ray.tfar[k];
               }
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
