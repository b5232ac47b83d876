#include "feudalnav/actors/vision/hamming_knn.hpp"

#include <climits>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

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

#if defined(__x86_64__) || defined(__i386__)
#define FN_HAMMING_X86 1
#endif

#ifdef FN_HAMMING_X86
// The same search compiled with the popcnt instruction (x86 CPUs since 2008).
__attribute__((target("popcnt"))) void search_popcnt(const cv::Mat& q, const cv::Mat& t, BestTwo* b) {
  search_rows(q, t, b);
}

// Offers a block's eight distances `sum` (rows first_row...) to one query's
// best two, those among `valid` below its second best, in row order.
__attribute__((target("avx512f"), always_inline)) inline void offer_block(__m512i sum, __mmask8 valid, int first_row,
                                                                         BestTwo& b) {
  const __mmask8 below = valid & _mm512_cmplt_epi64_mask(sum, _mm512_set1_epi64(b.distance[1]));
  if (below == 0) return;
  alignas(64) std::int64_t d[8];
  _mm512_store_si512(d, sum);
  for (int lane = 0; lane < 8; ++lane)
    if (below & (1u << lane)) b.offer(int(d[lane]), first_row + lane);
}

// ORB's 32-byte rows eight train rows at a time with AVX-512's 64-bit popcount
// (VPOPCNTDQ): the train rows are laid out word-major in blocks of eight, so
// one XOR and one popcount per word give eight distances. Exact: a block's
// distances are offered in row order, and only those below the second-best
// distance at the block's start (which can only fall within the block), so
// every row the scalar scan would take is taken, in the same order.
__attribute__((target("avx512f,avx512vpopcntdq"))) void search_avx512_orb(const cv::Mat& query, const cv::Mat& train,
                                                                           BestTwo* best) {
  constexpr int kLanes = 8, kWords = 4;
  const int blocks = (train.rows + kLanes - 1) / kLanes;
  std::vector<std::uint64_t> words(std::size_t(blocks) * kWords * kLanes, 0);
  for (int j = 0; j < train.rows; ++j)
    for (int w = 0; w < kWords; ++w)
      words[(std::size_t(j / kLanes) * kWords + std::size_t(w)) * kLanes + std::size_t(j % kLanes)] =
          word_at(train.ptr<std::uint8_t>(j) + 8 * w);
  const int tail = train.rows % kLanes;
  const __mmask8 last_valid = tail == 0 ? __mmask8(0xff) : __mmask8((1u << tail) - 1);
  for (int i = 0; i < query.rows; ++i) {
    const std::uint8_t* qi = query.ptr<std::uint8_t>(i);
    __m512i q[kWords];
    for (int w = 0; w < kWords; ++w) q[w] = _mm512_set1_epi64(static_cast<long long>(word_at(qi + 8 * w)));
    const std::uint64_t* block = words.data();
    for (int k = 0; k < blocks; ++k, block += kWords * kLanes) {
      __m512i sum = _mm512_popcnt_epi64(_mm512_xor_si512(q[0], _mm512_loadu_si512(block)));
      for (int w = 1; w < kWords; ++w)
        sum = _mm512_add_epi64(sum, _mm512_popcnt_epi64(_mm512_xor_si512(q[w], _mm512_loadu_si512(block + w * kLanes))));
      offer_block(sum, k == blocks - 1 ? last_valid : __mmask8(0xff), k * kLanes, best[i]);
    }
  }
}

bool has_avx512_popcount() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vpopcntdq");
  return yes;
}
#endif
void search_portable(const cv::Mat& q, const cv::Mat& t, BestTwo* b) { search_rows(q, t, b); }

void search(const cv::Mat& q, const cv::Mat& t, BestTwo* b, HammingCode code) {
#ifdef FN_HAMMING_X86
  static const bool has_popcnt = __builtin_cpu_supports("popcnt");
  if (code == HammingCode::Fastest && q.cols == 32 && has_avx512_popcount()) return search_avx512_orb(q, t, b);
  if ((code == HammingCode::Fastest || code == HammingCode::Popcnt) && has_popcnt) return search_popcnt(q, t, b);
#endif
  (void)code;
  search_portable(q, t, b);
}

}  // namespace

const char* hamming_search_name(HammingCode code, int bytes) {
#ifdef FN_HAMMING_X86
  if (code == HammingCode::Fastest && bytes == 32 && has_avx512_popcount()) return "avx512-vpopcntdq";
  if (code != HammingCode::Portable && __builtin_cpu_supports("popcnt")) return "popcnt";
#endif
  (void)code;
  (void)bytes;
  return "portable";
}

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
