// Brute-force two-nearest-neighbour search of binary descriptors (ORB,
// AKAZE) by Hamming distance: what cv::BFMatcher(NORM_HAMMING).knnMatch(q, t,
// k = 2) returns, match for match and tie for tie, several times faster. It
// was a quarter of every agent step (docs/BENCHMARKS.md): OpenCV computes each
// distance through a generic per-pair call, this compares whole 64-bit words
// with the CPU's popcount, eight rows at a time with AVX-512 where the CPU
// has it (a portable path gives the same on other CPUs).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace fn::vision {

/// Which compiled search runs: the fastest this CPU has (for ORB's 32-byte
/// rows, AVX-512's popcount eight rows at a time where the CPU has
/// VPOPCNTDQ; else the popcnt instruction on x86), the scalar popcnt one, or
/// the portable one. All give the same matches (tests compare each with OpenCV).
enum class HammingCode { Fastest, Popcnt, Portable };

/// The search `code` runs on this CPU for rows of `bytes` bytes:
/// "avx512-vpopcntdq", "popcnt" or "portable" (benchmarks print it).
const char* hamming_search_name(HammingCode code, int bytes);

/// The two nearest rows of `train` for every row of `query` (both CV_8U, one
/// descriptor per row, the same width). Row i of the result is query i's
/// matches, nearest first, as cv::DMatch(i, train row, image 0, distance); a
/// train row that ties with an earlier one at the same distance comes after
/// it, as OpenCV's. Rows have two matches when `train` has at least two rows,
/// one when it has one; no rows at all when either input is empty. Throws
/// std::invalid_argument on mismatched inputs.
std::vector<std::vector<cv::DMatch>> hamming_knn2(const cv::Mat& query, const cv::Mat& train,
                                                  HammingCode code = HammingCode::Fastest);

}  // namespace fn::vision
