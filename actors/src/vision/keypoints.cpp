#include "feudalnav/actors/vision/keypoints.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "feudalnav/actors/vision/cv_image.hpp"
#include "feudalnav/actors/vision/hamming_knn.hpp"

namespace fn::vision {

Detector parse_detector(const std::string& name) {
  if (name == "orb") return Detector::Orb;
  if (name == "akaze") return Detector::Akaze;
  if (name == "sift") return Detector::Sift;
  throw std::invalid_argument("unknown keypoint detector '" + name + "' (choose orb, akaze or sift)");
}

struct KeypointMatcher::Impl {
  cv::Ptr<cv::Feature2D> feature;
  cv::Ptr<cv::DescriptorMatcher> matcher;  // SIFT's (L2); binary descriptors use hamming_knn2
  bool binary = false;
  int max_features = 0;
  double ratio = 0.8;
};

KeypointMatcher::KeypointMatcher(Detector detector, int max_features, double ratio, int fast_threshold)
    : impl_(std::make_unique<Impl>()) {
  impl_->max_features = max_features;
  impl_->ratio = ratio;
  switch (detector) {
    case Detector::Orb:
      // OpenCV's defaults but the FAST threshold (scale 1.2, 8 levels, edge 31, Harris score, patch 31).
      impl_->feature = cv::ORB::create(max_features, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, fast_threshold);
      impl_->binary = true;
      break;
    case Detector::Akaze:
      impl_->feature = cv::AKAZE::create();
      impl_->binary = true;
      break;
    case Detector::Sift:
      impl_->feature = cv::SIFT::create(max_features);
      impl_->matcher = cv::BFMatcher::create(cv::NORM_L2);
      break;
  }
}

KeypointMatcher::~KeypointMatcher() = default;
KeypointMatcher::KeypointMatcher(KeypointMatcher&&) noexcept = default;
KeypointMatcher& KeypointMatcher::operator=(KeypointMatcher&&) noexcept = default;

Features KeypointMatcher::detect(const cv::Mat& image, const cv::Mat& mask) const {
  cv::Mat gray;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_RGB2GRAY);
  else gray = image;
  Features f;
  impl_->feature->detectAndCompute(gray, mask, f.keypoints, f.descriptors);
  // AKAZE has no cap of its own: keep the strongest responses.
  if (int(f.keypoints.size()) > impl_->max_features) {
    std::vector<int> order(f.keypoints.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return f.keypoints[a].response > f.keypoints[b].response; });
    order.resize(impl_->max_features);
    Features kept;
    kept.descriptors = cv::Mat(int(order.size()), f.descriptors.cols, f.descriptors.type());
    for (std::size_t i = 0; i < order.size(); ++i) {
      kept.keypoints.push_back(f.keypoints[order[i]]);
      f.descriptors.row(order[i]).copyTo(kept.descriptors.row(int(i)));
    }
    return kept;
  }
  return f;
}

MatchResult KeypointMatcher::match(const Features& query, const Features& train, Geometry geometry,
                                   int min_inliers) const {
  MatchResult r;
  if (query.keypoints.size() < 2 || train.keypoints.size() < 2) return r;
  std::vector<std::vector<cv::DMatch>> knn;
  if (impl_->binary) knn = hamming_knn2(query.descriptors, train.descriptors);
  else impl_->matcher->knnMatch(query.descriptors, train.descriptors, knn, 2);
  std::vector<cv::Point2f> a, b;
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < impl_->ratio * m[1].distance) {
      a.push_back(query.keypoints[m[0].queryIdx].pt);
      b.push_back(train.keypoints[m[0].trainIdx].pt);
    }
  r.tentative = int(a.size());
  const std::size_t needed = geometry == Geometry::Fundamental ? 8 : 4;
  // Too few tentative matches to reach min_inliers: RANSAC cannot change the verdict.
  if (a.size() < std::max(needed, std::size_t(std::max(0, min_inliers)))) return r;
  std::vector<unsigned char> inlier;
  cv::Mat model = geometry == Geometry::Fundamental ? cv::findFundamentalMat(a, b, cv::FM_RANSAC, 3.0, 0.99, inlier)
                                                    : cv::findHomography(a, b, cv::RANSAC, 5.0, inlier);
  if (model.empty() || inlier.size() != b.size()) return r;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (inlier[i]) {
      r.points.push_back(b[i]);
      r.query_points.push_back(a[i]);
      r.mean += b[i];
    }
  r.inliers = int(r.points.size());
  if (r.inliers > 0) r.mean *= 1.0f / float(r.inliers);
  return r;
}

float depth_at(const cv::Mat& depth, float x, float y, int r) {
  const int cx = int(std::lround(x)), cy = int(std::lround(y));
  std::vector<float> v;
  for (int yy = std::max(0, cy - r); yy <= std::min(depth.rows - 1, cy + r); ++yy)
    for (int xx = std::max(0, cx - r); xx <= std::min(depth.cols - 1, cx + r); ++xx) {
      const float d = depth.at<float>(yy, xx);
      if (d > 0 && std::isfinite(d)) v.push_back(d);
    }
  if (v.empty()) return 0.0f;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace fn::vision
