#include "feudalnav/actors/vision/view_similarity.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace fn::vision {

ViewDescriptor describe_view(const cv::Mat& image, const ViewSimilarityConfig& c) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    throw std::invalid_argument("describe_view: expected an 8-bit RGB or grey image");
  cv::Mat grey;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  else grey = image;
  cv::Mat small;
  cv::resize(grey, small, cv::Size(c.width, c.height), 0, 0, cv::INTER_AREA);
  small.convertTo(small, CV_32F, 1.0 / 255.0);
  if (c.blur > 0) cv::GaussianBlur(small, small, cv::Size(0, 0), c.blur);
  return ViewDescriptor{small};
}

double view_similarity(const ViewDescriptor& goal, const ViewDescriptor& view, int max_shift) {
  if (goal.empty() || view.empty() || goal.pixels.size() != view.pixels.size())
    throw std::invalid_argument("view_similarity: descriptors of different sizes");
  const int w = goal.pixels.cols, h = goal.pixels.rows;
  max_shift = std::min(max_shift, w / 2);
  double best = -1.0;
  for (int s = -max_shift; s <= max_shift; ++s) {
    // goal column x + s against view column x, over the columns both have
    const int x0 = std::max(0, -s), x1 = std::min(w, w - s);
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    for (int y = 0; y < h; ++y) {
      const float* a = goal.pixels.ptr<float>(y);
      const float* b = view.pixels.ptr<float>(y);
      for (int x = x0; x < x1; ++x) {
        const double p = a[x + s], q = b[x];
        sa += p, sb += q, saa += p * p, sbb += q * q, sab += p * q;
      }
    }
    const double n = double(h) * (x1 - x0);
    const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
    if (va <= 1e-9 || vb <= 1e-9) continue;  // a flat image says nothing
    best = std::max(best, (sab - sa * sb / n) / std::sqrt(va * vb));
  }
  return best;
}

}  // namespace fn::vision
