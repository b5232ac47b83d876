#include "feudalnav/actors/vision/hamming_knn.hpp"

#include <climits>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace fn::vision {
namespace {

inline std::uint64_t word_at(const std::uint8_t* p) {
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}

// The two nearest train rows of one query row, updated exactly as OpenCV's
// batchDistance does: a row enters only when strictly nearer than the second
// best, so of equal distances the earlier row stays ahead.
struct BestTwo {
  int distance[2] = {INT_MAX, INT_MAX};
  int index[2] = {-1, -1};
  void offer(int d, int j) {
    if (d >= distance[1]) return;
    if (d < distance[0]) {
      distance[1] = distance[0];
      index[1] = index[0];
      distance[0] = d;
      index[0] = j;
    } else {
      distance[1] = d;
      index[1] = j;
    }
  }
};

// Distances from one query row to every train row, `kWords` 64-bit words and
// `tail` bytes each (a constant kWords lets the compiler unroll ORB's four).
template <int kWords>
__attribute__((always_inline)) inline void scan(const std::uint8_t* qi, int words, int tail, const cv::Mat& train,
                                                BestTwo& best) {
  if (kWords > 0) words = kWords;
  std::uint64_t q[8] = {};
  for (int w = 0; w < words && w < 8; ++w) q[w] = word_at(qi + 8 * w);
  for (int j = 0; j < train.rows; ++j) {
    const std::uint8_t* tj = train.ptr<std::uint8_t>(j);
    int d = 0;
    for (int w = 0; w < words; ++w) d += __builtin_popcountll((w < 8 ? q[w] : word_at(qi + 8 * w)) ^ word_at(tj + 8 * w));
    for (int k = 8 * words; k < 8 * words + tail; ++k) d += __builtin_popcount(unsigned(qi[k] ^ tj[k]));
    best.offer(d, j);
  }
}

__attribute__((always_inline)) inline void search_rows(const cv::Mat& query, const cv::Mat& train, BestTwo* best) {
  const int words = query.cols / 8, tail = query.cols % 8;
  for (int i = 0; i < query.rows; ++i) {
    if (query.cols == 32) scan<4>(query.ptr<std::uint8_t>(i), 4, 0, train, best[i]);  // ORB
    else scan<0>(query.ptr<std::uint8_t>(i), words, tail, train, best[i]);
  }
}

// The same search compiled with the popcnt instruction (x86 CPUs since 2008)
// and without it, chosen from the CPU. Both give the same distances.
#if defined(__x86_64__) || defined(__i386__)
__attribute__((target("popcnt"))) void search_popcnt(const cv::Mat& q, const cv::Mat& t, BestTwo* b) {
  search_rows(q, t, b);
}
#endif
void search_portable(const cv::Mat& q, const cv::Mat& t, BestTwo* b) { search_rows(q, t, b); }

void search(const cv::Mat& q, const cv::Mat& t, BestTwo* b, HammingCode code) {
#if defined(__x86_64__) || defined(__i386__)
  static const bool has_popcnt = __builtin_cpu_supports("popcnt");
  if (code == HammingCode::Fastest && has_popcnt) return search_popcnt(q, t, b);
#endif
  (void)code;
  search_portable(q, t, b);
}

}  // namespace

std::vector<std::vector<cv::DMatch>> hamming_knn2(const cv::Mat& query, const cv::Mat& train, HammingCode code) {
  if (query.empty() || train.empty()) return {};  // as OpenCV: no rows at all
  if (query.type() != CV_8UC1 || train.type() != CV_8UC1 || query.cols != train.cols)
    throw std::invalid_argument("hamming_knn2: descriptors must be CV_8U rows of one width (got " +
                                std::to_string(query.cols) + " and " + std::to_string(train.cols) + " bytes)");
  std::vector<BestTwo> best(std::size_t(query.rows));
  search(query, train, best.data(), code);
  std::vector<std::vector<cv::DMatch>> out(std::size_t(query.rows));
  for (int i = 0; i < query.rows; ++i) {
    const BestTwo& b = best[std::size_t(i)];
    for (int k = 0; k < 2 && b.index[k] >= 0; ++k) out[std::size_t(i)].emplace_back(i, b.index[k], 0, float(b.distance[k]));
  }
  return out;
}

}  // namespace fn::vision
