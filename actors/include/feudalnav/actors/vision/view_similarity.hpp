// Whole-view similarity of an observation to the goal image: a second way to
// recognise the goal that needs no keypoints. Keypoint matching finds few
// corners on plain walls (a goal view facing one has tens of ORB keypoints
// where a textured one has hundreds), but the view's layout (where walls,
// floor, furniture and doorways fall in the image) is still there. Both images
// are reduced to a small, blurred grey image normalised to zero mean and unit
// variance (so brightness and contrast do not count), and compared by
// normalised cross-correlation, the best over small horizontal shifts (a
// heading a few degrees off the goal's).
#pragma once

#include <opencv2/core.hpp>

namespace fn::vision {

/// What a view is reduced to; `pixels` is CV_32FC1, `width` x `height`.
struct ViewDescriptor {
  cv::Mat pixels;
  bool empty() const { return pixels.empty(); }
};

struct ViewSimilarityConfig {
  int width = 64;        ///< descriptor size, pixels (the 640 x 480 view is averaged down to it)
  int height = 48;
  double blur = 1.0;     ///< Gaussian sigma on the small image, pixels
  int max_shift = 6;     ///< horizontal shifts tried, +-pixels of the small image (6 of 64 = 11 deg at 120 deg fov)
};

/// The descriptor of an 8-bit RGB (or grey) image.
ViewDescriptor describe_view(const cv::Mat& image, const ViewSimilarityConfig& config);

/// Normalised cross-correlation in [-1, 1] of two descriptors of one config,
/// the highest over shifts of -max_shift .. max_shift columns (each shift on
/// the columns both images share, renormalised there). 1 = the same view.
double view_similarity(const ViewDescriptor& goal, const ViewDescriptor& view, int max_shift);

}  // namespace fn::vision
