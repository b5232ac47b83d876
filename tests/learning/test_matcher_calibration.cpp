// The goal matcher's calibration curves (feudalnav calibrate-matcher): which samples each
// curve counts, on crafted samples.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "feudalnav/learning/matcher_calibration.hpp"

namespace {

TEST(MatcherCalibration, TheViewCuesCurveCountsOnlyGoalsWithinTheKeypointGateAndTheMatchersOnlyPathViews) {
  using fn::calibration::Sample;
  // {confidence, distance, depth, positive, view similarity, goal keypoints, on the path}
  const std::vector<Sample> samples = {{0.2f, 0.5f, 1.0f, true, 0.9f, 100, true},
                                       {0.9f, 4.0f, 2.0f, false, 0.8f, 100, false},
                                       {0.1f, 6.0f, 3.0f, false, 0.95f, 900, true}};
  const auto at = [](const std::vector<fn::calibration::CurvePoint>& curve, double th) {
    return curve.at(std::size_t(std::lround(th * 100)));
  };
  const auto gated = fn::calibration::view_precision_recall(samples, 300);
  EXPECT_DOUBLE_EQ(at(gated, 0.85).precision, 1.0);  // the 900-keypoint goal's view is left out
  EXPECT_DOUBLE_EQ(at(gated, 0.85).recall, 1.0);
  EXPECT_DOUBLE_EQ(at(gated, 0.5).precision, 0.5);   // the random view counts as a negative
  EXPECT_DOUBLE_EQ(at(fn::calibration::view_precision_recall(samples, 1000), 0.85).precision, 0.5);
  // The matcher's curve: path views only, so the random view's confidence 0.9 is no false positive.
  const auto matcher = fn::calibration::precision_recall(samples);
  EXPECT_DOUBLE_EQ(at(matcher, 0.15).precision, 1.0);
  EXPECT_DOUBLE_EQ(at(matcher, 0.05).precision, 0.5);
}

}  // namespace
