// The matcher's own Hamming two-nearest-neighbour search against OpenCV's
// BFMatcher, which it replaces: the same matches, distances and tie order, so
// that every agent's actions stay what they were.
#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "feudalnav/actors/vision/hamming_knn.hpp"

namespace {

// `rows` descriptors of `bytes` each; with `alphabet` > 0, every row is one of
// that many distinct rows, so that many distances tie.
cv::Mat descriptors(int rows, int bytes, std::uint32_t seed, int alphabet = 0) {
  std::mt19937 rng(seed);
  cv::Mat distinct(alphabet > 0 ? alphabet : rows, bytes, CV_8U);
  for (int i = 0; i < distinct.rows; ++i)
    for (int j = 0; j < bytes; ++j) distinct.at<std::uint8_t>(i, j) = std::uint8_t(rng());
  if (alphabet == 0) return distinct;
  cv::Mat out(rows, bytes, CV_8U);
  for (int i = 0; i < rows; ++i) distinct.row(int(rng() % std::uint32_t(alphabet))).copyTo(out.row(i));
  return out;
}

void expect_same_as_opencv(const cv::Mat& query, const cv::Mat& train,
                           fn::vision::HammingCode code = fn::vision::HammingCode::Fastest) {
  std::vector<std::vector<cv::DMatch>> expected;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(query, train, expected, 2);
  const auto got = fn::vision::hamming_knn2(query, train, code);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].size(), expected[i].size()) << "query " << i;
    for (std::size_t k = 0; k < got[i].size(); ++k) {
      EXPECT_EQ(got[i][k].queryIdx, expected[i][k].queryIdx) << "query " << i << " match " << k;
      EXPECT_EQ(got[i][k].trainIdx, expected[i][k].trainIdx) << "query " << i << " match " << k;
      EXPECT_EQ(got[i][k].imgIdx, expected[i][k].imgIdx) << "query " << i << " match " << k;
      EXPECT_EQ(got[i][k].distance, expected[i][k].distance) << "query " << i << " match " << k;
    }
  }
}

TEST(HammingKnn, OrbWidthDescriptorsMatchAsOpenCvMatchesThem) {
  expect_same_as_opencv(descriptors(500, 32, 1), descriptors(700, 32, 2));
}

TEST(HammingKnn, TiesKeepOpenCvsOrder) {
  // Eight distinct rows among 300: most distances tie, some are zero.
  expect_same_as_opencv(descriptors(200, 32, 3, 8), descriptors(300, 32, 4, 8));
  // Every train row the same: both neighbours tie with the first rows.
  expect_same_as_opencv(descriptors(50, 32, 5), descriptors(40, 32, 6, 1));
}

TEST(HammingKnn, WidthsThatAreNotWholeWordsMatchToo) {
  expect_same_as_opencv(descriptors(120, 61, 7), descriptors(150, 61, 8));  // AKAZE
  expect_same_as_opencv(descriptors(60, 5, 9, 4), descriptors(90, 5, 10, 4));
  expect_same_as_opencv(descriptors(60, 64, 11), descriptors(90, 64, 12));
  expect_same_as_opencv(descriptors(60, 100, 20), descriptors(90, 100, 21));  // past 8 words
}

TEST(HammingKnn, RowsOfALargerMatrixMatchAsTheirCopies) {
  // Column ranges: rows that are not contiguous in memory.
  const cv::Mat q = descriptors(80, 48, 22), t = descriptors(120, 48, 23);
  expect_same_as_opencv(q(cv::Rect(8, 0, 32, q.rows)), t(cv::Rect(16, 0, 32, t.rows)));
}

TEST(HammingKnn, ThePortableSearchMatchesAsOpenCvMatchesToo) {
  const cv::Mat q = descriptors(300, 61, 24, 16), t = descriptors(400, 61, 25, 16);
  expect_same_as_opencv(q, t, fn::vision::HammingCode::Portable);
  expect_same_as_opencv(descriptors(300, 32, 26), descriptors(400, 32, 27), fn::vision::HammingCode::Portable);
}

TEST(HammingKnn, EveryCompiledSearchMatchesAsOpenCvForEveryBlockTail) {
  // The AVX-512 search takes train rows eight at a time: every remainder, with many ties.
  for (int rows = 1; rows <= 17; ++rows)
    for (auto code : {fn::vision::HammingCode::Fastest, fn::vision::HammingCode::Popcnt})
      expect_same_as_opencv(descriptors(40, 32, 30 + std::uint32_t(rows), 6), descriptors(rows, 32, 60 + std::uint32_t(rows), 6),
                            code);
  expect_same_as_opencv(descriptors(1000, 32, 90), descriptors(1003, 32, 91), fn::vision::HammingCode::Popcnt);
  EXPECT_STRNE(fn::vision::hamming_search_name(fn::vision::HammingCode::Portable, 32), "");
  EXPECT_STREQ(fn::vision::hamming_search_name(fn::vision::HammingCode::Portable, 32), "portable");
}

TEST(HammingKnn, OneTrainRowGivesOneMatchEach) {
  expect_same_as_opencv(descriptors(10, 32, 13), descriptors(1, 32, 14));
}

TEST(HammingKnn, RealOrbDescriptorsOfTwoImagesMatchAsOpenCvMatchesThem) {
  std::mt19937 rng(15);
  cv::Mat a(240, 320, CV_8U), b;
  for (int y = 0; y < a.rows; y += 8)
    for (int x = 0; x < a.cols; x += 8) a(cv::Rect(x, y, 8, 8)).setTo(int(rng() % 256));
  cv::GaussianBlur(a, a, cv::Size(3, 3), 0);
  cv::warpAffine(a, b, cv::getRotationMatrix2D({160, 120}, 7, 1.05), a.size());
  auto orb = cv::ORB::create(500);
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  orb->detectAndCompute(a, cv::noArray(), ka, da);
  orb->detectAndCompute(b, cv::noArray(), kb, db);
  ASSERT_GT(da.rows, 100);
  ASSERT_GT(db.rows, 100);
  expect_same_as_opencv(da, db);
}

TEST(HammingKnn, MismatchedDescriptorsAreRefused) {
  EXPECT_THROW(fn::vision::hamming_knn2(descriptors(4, 32, 16), descriptors(4, 61, 17)), std::invalid_argument);
  cv::Mat floats(4, 8, CV_32F, cv::Scalar(0));
  EXPECT_THROW(fn::vision::hamming_knn2(floats, floats), std::invalid_argument);
  EXPECT_EQ(fn::vision::hamming_knn2(cv::Mat(), descriptors(4, 32, 18)).size(), 0u);
  EXPECT_EQ(fn::vision::hamming_knn2(descriptors(3, 32, 19), cv::Mat()).size(), 0u);
}

}  // namespace
