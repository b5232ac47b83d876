// Brute-force two-nearest-neighbour search of binary descriptors (ORB,
// AKAZE) by Hamming distance: what cv::BFMatcher(NORM_HAMMING).knnMatch(q, t,
// k = 2) returns, match for match and tie for tie, several times faster. It
// was a quarter of every agent step (docs/BENCHMARKS.md): OpenCV computes each
// distance through a generic per-pair call, this compares whole 64-bit words
// with the CPU's popcount.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace fn::vision {

/// The two nearest rows of `train` for every row of `query` (both CV_8U, one
/// descriptor per row, the same width). Row i of the result is query i's
/// matches, nearest first, as cv::DMatch(i, train row, distance); a train row
/// that ties with an earlier one at the same distance comes after it, as
/// OpenCV's. Rows have two matches when `train` has at least two rows, one
/// when it has one. Throws std::invalid_argument on mismatched inputs.
std::vector<std::vector<cv::DMatch>> hamming_knn2(const cv::Mat& query, const cv::Mat& train);

}  // namespace fn::vision
