// NRNS episode files: round trip, and clear errors naming the file for corrupt input.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "feudalnav/sim/episodes.hpp"

using namespace fn::sim;
namespace fs = std::filesystem;

namespace {
std::string tmp(const std::string& name) { return (fs::temp_directory_path() / ("fn_ep_" + name)).string(); }

void write_raw(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void write_gz_text(const std::string& path, const std::string& text) {
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
}

std::string message_of(const std::string& path) {
  try {
    read_episodes(path);
  } catch (const EpisodeFormatError& e) {
    return e.what();
  }
  return "";
}

Episode sample(int k) {
  Episode e;
  e.episode_id = std::to_string(k);
  e.scene_id = "data/scene_datasets/gibson/Cantwell.glb";
  e.start_position = {1.5f + k, 0.1f, -2.25f};
  e.start_rotation = {0, 0.3826834f, 0, 0.9238795f};
  e.goal_position = {3.0f, 0.1f, 4.0f};
  e.goal_rotation = {0, -0.5f, 0, 0.8660254f};
  e.length_shortest = 6.5f + k;
  e.euclidean_distance = 6.0f;
  e.heading_difference_deg = 10.0f;
  e.follower_actions = 33;
  e.category = Category{PathType::Straight, Difficulty::Hard};
  return e;
}

const char* kValid =
    R"({"episodes": [{"episode_id": "7", "scene_id": "a/B.glb", "start_position": [1, 2, 3],
        "start_rotation": [0, 0, 0, 1], "goals": [{"position": [4, 5, 6], "rotation": [0, 1, 0, 0]}],
        "length_shortest": 3.5}]})";
}  // namespace

TEST(EpisodeIO, RoundTrip) {
  std::vector<Episode> in = {sample(0), sample(1), sample(2)};
  const std::string p = tmp("straight_hard.json.gz");
  write_episodes(p, in);
  const auto out = read_episodes(p);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    EXPECT_EQ(out[k].episode_id, in[k].episode_id);
    EXPECT_EQ(out[k].scene_id, in[k].scene_id);
    EXPECT_TRUE(out[k].start_position.isApprox(in[k].start_position));
    EXPECT_TRUE(out[k].start_rotation.isApprox(in[k].start_rotation));
    EXPECT_TRUE(out[k].goal_position.isApprox(in[k].goal_position));
    EXPECT_TRUE(out[k].goal_rotation.isApprox(in[k].goal_rotation));
    EXPECT_FLOAT_EQ(out[k].length_shortest, in[k].length_shortest);
    EXPECT_FLOAT_EQ(out[k].euclidean_distance, 6.0f);
    EXPECT_EQ(out[k].follower_actions, 33);
    ASSERT_TRUE(out[k].category);
    EXPECT_EQ(*out[k].category, *in[k].category);
  }
  // Plain NRNS-style episodes (integer ids, no info) read too.
  const std::string q = tmp("plain.json.gz");
  write_gz_text(q, kValid);
  const auto plain = read_episodes(q);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].episode_id, "7");
  EXPECT_FALSE(plain[0].category);
  fs::remove(p);
  fs::remove(q);
}

TEST(EpisodeIO, NotGzipNamesTheFile) {
  const std::string p = tmp("not_gzip.json.gz");
  write_raw(p, kValid);
  const std::string m = message_of(p);
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("not a gzip"), std::string::npos) << m;
  fs::remove(p);
}

TEST(EpisodeIO, TruncatedGzipNamesTheFile) {
  const std::string p = tmp("truncated.json.gz");
  std::vector<Episode> many;
  for (int k = 0; k < 200; ++k) many.push_back(sample(k));
  write_episodes(p, many);
  const auto size = fs::file_size(p);
  fs::resize_file(p, size / 2);
  const std::string m = message_of(p);
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  fs::remove(p);
}

TEST(EpisodeIO, NanAndBadVectorsNameFileAndEpisode) {
  const std::string p = tmp("nan.json.gz");
  std::string bad = kValid;
  bad.replace(bad.find("[1, 2, 3]"), 9, "[1, NaN, 3]");
  write_gz_text(p, bad);
  std::string m = message_of(p);
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("episode 7"), std::string::npos) << m;
  EXPECT_NE(m.find("start_position"), std::string::npos) << m;

  bad = kValid;
  bad.replace(bad.find("[0, 0, 0, 1]"), 12, "[0, 0, 1]");
  write_gz_text(p, bad);
  m = message_of(p);
  EXPECT_NE(m.find("episode 7"), std::string::npos) << m;
  EXPECT_NE(m.find("start_rotation"), std::string::npos) << m;

  // Finite doubles that overflow float (and Embree's ray checks) downstream.
  bad = kValid;
  bad.replace(bad.find("[0, 0, 0, 1]"), 12, "[0, 1e300, 0, 1]");
  write_gz_text(p, bad);
  m = message_of(p);
  EXPECT_NE(m.find("\"start_rotation\"[1] = 1e+300 is beyond the largest coordinate"), std::string::npos) << m;
  bad = kValid;
  bad.replace(bad.find("[1, 2, 3]"), 9, "[1, -9.2e18, 3]");
  write_gz_text(p, bad);
  m = message_of(p);
  EXPECT_NE(m.find("start_position"), std::string::npos) << m;
  EXPECT_NE(m.find("beyond the largest coordinate"), std::string::npos) << m;

  bad = kValid;
  bad.replace(bad.find("3.5"), 3, "Infinity");
  write_gz_text(p, bad);
  m = message_of(p);
  EXPECT_NE(m.find("length_shortest"), std::string::npos) << m;

  write_gz_text(p, "{\"episodes\": [ {\"episode_id\": 1, ");
  m = message_of(p);
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("JSON"), std::string::npos) << m;

  write_gz_text(p, "{\"episodes\": 3}");
  EXPECT_NE(message_of(p).find("episodes"), std::string::npos);
  fs::remove(p);
  EXPECT_NE(message_of(tmp("missing_file.json.gz")).find("cannot open"), std::string::npos);
}

// /dev/zero was read for ever; a directory failed obscurely.
TEST(EpisodeIO, WhatIsNotARegularFileIsRefusedAtOnce) {
  for (const std::string& p : {std::string("/dev/zero"), ::testing::TempDir()}) {
    const std::string m = message_of(p);
    EXPECT_NE(m.find(p + ": not a regular file"), std::string::npos) << m;
  }
}

// A small .json.gz that expands to a document of millions of values took 10x
// its text in memory to parse; the value count and depth are checked first.
TEST(EpisodeIO, JsonBombsAreRefusedBeforeTheyAreBuilt) {
  const std::string p = tmp("bomb.json.gz");
  std::string flat = "{\"episodes\": [";
  flat.reserve(flat.size() + 2 * 6'000'000 + 4);
  for (int k = 0; k < 6'000'000; ++k) flat += "0,";
  flat += "0]}";
  write_gz_text(p, flat);
  EXPECT_LT(fs::file_size(p), 200'000u) << "the bomb should be small on disk";
  std::string m = message_of(p);
  EXPECT_NE(m.find(p + ": more than 4194304 JSON values"), std::string::npos) << m;

  write_gz_text(p, "{\"episodes\": " + std::string(1000, '[') + std::string(1000, ']') + "}");
  m = message_of(p);
  EXPECT_NE(m.find(p + ": JSON nested deeper than 64 levels"), std::string::npos) << m;
  fs::remove(p);
}

TEST(EpisodeIO, RandomBytesNeverCrash) {
  std::mt19937 rng(1);
  std::string good;
  {
    const std::string p = tmp("fuzz_src.json.gz");
    write_episodes(p, {sample(0), sample(1)});
    std::ifstream f(p, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(f), {});
    fs::remove(p);
  }
  for (int k = 0; k < 300; ++k) {
    std::string b = good;
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int f = 0; f < flips; ++f) b[rng() % b.size()] = static_cast<char>(rng());
    if (rng() % 3 == 0) b.resize(rng() % b.size());
    try {
      parse_episodes(b, "fuzz");
    } catch (const EpisodeFormatError& e) {
      EXPECT_NE(std::string(e.what()).find("fuzz"), std::string::npos);
    }
  }
}
