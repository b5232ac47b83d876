// Recognisability: ORB + ratio test + fundamental-matrix RANSAC inliers.
// Views are rendered at the paper's resolution; poses are free standing
// spots found with rays, so no view starts inside furniture.
#include "feudalnav/sim/recognisability.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/scene_query.hpp"
#include "rng.hpp"

namespace fn::sim {

namespace {

struct Features {
  std::vector<cv::KeyPoint> kp;
  cv::Mat desc;
};

Features describe(const RgbdFrame& f, cv::Ptr<cv::ORB>& orb) {
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data())), gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  Features out;
  orb->detectAndCompute(gray, cv::noArray(), out.kp, out.desc);
  return out;
}

int inliers(const Features& a, const Features& b, float ratio, float ransac_px, int* matches = nullptr) {
  if (matches) *matches = 0;
  if (a.desc.empty() || b.desc.empty() || a.kp.size() < 2 || b.kp.size() < 2) return 0;
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(a.desc, b.desc, knn, 2);
  std::vector<cv::Point2f> pa, pb;
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance) {
      pa.push_back(a.kp[m[0].queryIdx].pt);
      pb.push_back(b.kp[m[0].trainIdx].pt);
    }
  if (matches) *matches = static_cast<int>(pa.size());
  if (pa.size() < 8) return 0;
  std::vector<unsigned char> mask;
  const cv::Mat F = cv::findFundamentalMat(pa, pb, cv::FM_RANSAC, ransac_px, 0.99, mask);
  if (F.empty()) return 0;
  return cv::countNonZero(mask);
}

double median(std::vector<int> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool inside(const Room& r, const Eigen::Vector3f& p, float margin) {
  return p.x() > r.min_xz.x() + margin && p.x() < r.max_xz.x() - margin && p.z() > r.min_xz.y() + margin &&
         p.z() < r.max_xz.y() - margin;
}

/// A random free pose inside room r, or false.
bool random_pose(const RayScene& rs, const Room& r, detail::Rng& rng, Pose& out) {
  for (int t = 0; t < 40; ++t) {
    const Eigen::Vector3f c(rng.uniform(r.min_xz.x() + 0.3f, r.max_xz.x() - 0.3f), 0.0f,
                            rng.uniform(r.min_xz.y() + 0.3f, r.max_xz.y() - 0.3f));
    if (auto s = standing_spot(rs, c)) {
      out.position = *s;
      out.yaw = rng.uniform(0.0f, 6.2831853f);
      return true;
    }
  }
  return false;
}

}  // namespace

RecognisabilityReport measure_recognisability(const std::vector<std::string>& specs, const RecognisabilityOptions& o,
                                              void (*progress)(int, int)) {
  RecognisabilityReport rep;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(o.orb_features);
  detail::Rng rng(o.seed);
  CameraConfig cam;
  cam.width = o.width;
  cam.height = o.height;
  cam.hfov_deg = o.hfov_deg;
  int done = 0;
  for (const std::string& spec : specs) {
    auto rs = std::make_shared<RayScene>(load_scene(spec));
    const Renderer renderer(rs, cam);
    const auto& rooms = rs->scene().rooms;
    for (std::size_t r = 0; r < rooms.size(); ++r) {
      for (int k = 0; k < o.anchors_per_room; ++k) {
        Pose a;
        if (!random_pose(*rs, rooms[r], rng, a)) continue;
        // Partner view: 0.5-1.5 m away in the same room, heading within +-max_yaw_change.
        Pose b;
        bool found = false;
        for (int t = 0; t < 60 && !found; ++t) {
          const float d = rng.uniform(o.min_baseline, o.max_baseline), ang = rng.uniform(0.0f, 6.2831853f);
          const Eigen::Vector3f p = a.position + Eigen::Vector3f(d * std::cos(ang), 0, d * std::sin(ang));
          if (!inside(rooms[r], p, 0.1f)) continue;
          if (auto s = standing_spot(*rs, p)) {
            b.position = *s;
            b.yaw = a.yaw + rng.uniform(-1.0f, 1.0f) * o.max_yaw_change_deg * 3.14159265f / 180.0f;
            found = true;
          }
        }
        if (!found) continue;
        const Features fa = describe(renderer.render(a), orb), fb = describe(renderer.render(b), orb);
        int same_m = 0;
        const int same = inliers(fa, fb, o.ratio, o.ransac_px, &same_m);
        rep.same_room_matches.push_back(same_m);
        int best_other = -1;
        for (int v = 0; v < o.other_views && rooms.size() > 1; ++v) {
          std::size_t other = r;
          while (other == r) other = static_cast<std::size_t>(rng.integer(0, static_cast<int>(rooms.size()) - 1));
          Pose c;
          if (!random_pose(*rs, rooms[other], rng, c)) continue;
          int m = 0;
          const int n = inliers(fa, describe(renderer.render(c), orb), o.ratio, o.ransac_px, &m);
          rep.different_room_matches.push_back(m);
          rep.different_room.push_back(n);
          best_other = std::max(best_other, n);
        }
        rep.same_room.push_back(same);
        ++rep.anchors;
        if (best_other > same) ++rep.confused;
        if (best_other >= same) ++rep.tied_or_worse;
        if (same < 15) ++rep.same_below_15;
      }
    }
    if (progress) progress(++done, static_cast<int>(specs.size()));
  }
  rep.same_median = median(rep.same_room);
  rep.different_median = median(rep.different_room);
  rep.same_matches_median = median(rep.same_room_matches);
  rep.different_matches_median = median(rep.different_room_matches);
  return rep;
}

}  // namespace fn::sim
