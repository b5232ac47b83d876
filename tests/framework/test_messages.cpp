// Messages: CDR round trips, DDS round trips, and untrusted samples.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>
#include <fstream>
#include <iterator>
#include <thread>

#include "feudalnav/framework/cdr.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/recorder.hpp"
#include "feudalnav/framework/mcap_reader.hpp"
#include "feudalnav/framework/mcap_writer.hpp"

namespace {

std::shared_ptr<fn_Image> test_image() {
  auto img = fn::make_image(8, 4, 3, 0);
  for (std::uint32_t i = 0; i < img->data._length; ++i) img->data._buffer[i] = std::uint8_t(i * 7);
  img->stamp.episode = 12;
  img->stamp.tick = 34;
  return img;
}

TEST(Messages, CdrRoundTripKeepsEveryByte) {
  auto img = test_image();
  const auto bytes = fn::to_cdr(fn::message_type<fn_Image>(), img.get());
  auto back = std::static_pointer_cast<fn_Image>(fn::from_cdr(fn::message_type<fn_Image>(), bytes.data(), bytes.size()));
  EXPECT_EQ(back->stamp.episode, 12u);
  EXPECT_EQ(back->stamp.tick, 34u);
  ASSERT_EQ(back->data._length, img->data._length);
  EXPECT_EQ(0, std::memcmp(back->data._buffer, img->data._buffer, img->data._length));
}

TEST(Messages, TruncatedCdrIsRejected) {
  auto img = test_image();
  auto bytes = fn::to_cdr(fn::message_type<fn_Image>(), img.get());
  bytes.resize(bytes.size() - 10);
  EXPECT_THROW(fn::from_cdr(fn::message_type<fn_Image>(), bytes.data(), bytes.size()), std::runtime_error);
}

// An empty sample reached Cyclone's normaliser as a null buffer (UBSan; found by fuzz_sample).
TEST(Messages, EmptyCdrIsRejected) {
  const std::vector<std::uint8_t> none;
  for (const fn::MessageType* type : {&fn::message_type<fn_Image>(), &fn::message_type<fn_Scalar>()}) {
    try {
      fn::from_cdr(*type, none.data(), none.size());
      ADD_FAILURE() << type->name << ": an empty sample was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("empty serialized sample"), std::string::npos) << e.what();
    }
  }
}

TEST(Messages, ImageValidatorChecksDimensionsAgainstTheBuffer) {
  auto img = test_image();
  EXPECT_EQ(fn::validate_image(img.get()), "");
  img->width = 1000;  // claims more pixels than it carries
  EXPECT_NE(fn::validate_image(img.get()).find("carries 96 bytes"), std::string::npos) << fn::validate_image(img.get());
  img->width = 8;
  img->encoding = 9;
  EXPECT_NE(fn::validate_image(img.get()).find("unknown image encoding"), std::string::npos);
}

template <class Pred>
bool eventually(Pred p) {
  for (int i = 0; i < 400; ++i) {
    if (p()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(Messages, DdsRoundTripAndHostileSampleRejected) {
  fn::DdsContext dds;
  const auto& type = fn::message_type<fn_Image>();
  const auto topic = dds.topic(type, "fn_test_hostile_" + std::to_string(::getpid()));
  fn::QosSpec q;
  const auto w = dds.writer(topic, q);
  const auto r = dds.reader(topic, q);
  ASSERT_TRUE(eventually([&] {
    dds_publication_matched_status_t st;
    return dds_get_publication_matched_status(w, &st) == DDS_RETCODE_OK && st.current_count > 0;
  }));
  auto good = test_image();
  ASSERT_EQ(dds_write(w, good.get()), DDS_RETCODE_OK);
  // A hostile peer: declares 4096 x 4096 x 3 but sends 96 bytes.
  fn_Image hostile = *good;
  hostile.width = 4096;
  hostile.height = 4096;
  ASSERT_EQ(dds_write(w, &hostile), DDS_RETCODE_OK);
  std::vector<fn::TakenSample> got;
  ASSERT_TRUE(eventually([&] {
    for (auto& s : fn::take_all(r, type)) got.push_back(std::move(s));
    return got.size() >= 2;
  }));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(got[0].valid);
  const auto* first = static_cast<const fn_Image*>(got[0].message.get());
  EXPECT_EQ(first->data._length, 96u);
  EXPECT_EQ(first->data._buffer[5], good->data._buffer[5]);
  EXPECT_FALSE(got[1].valid);
  EXPECT_NE(got[1].why.find("4096x4096x3"), std::string::npos) << got[1].why;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string read_error(const std::string& path) {
  try {
    fn::read_recording(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Recording, RoundTripAndTruncation) {
  const std::string path = ::testing::TempDir() + "/rec_" + std::to_string(::getpid()) + ".mcap";
  {
    fn::Recorder rec(path);
    auto img = test_image();
    rec.write("cam.frame", fn::message_type<fn_Image>(), img.get());
    auto s = fn::make_message<fn_Scalar>();
    s->value = 2.5;
    rec.write("a.count", fn::message_type<fn_Scalar>(), s.get());
    EXPECT_EQ(rec.records(), 2u);
  }
  EXPECT_TRUE(fn::is_mcap_file(path));
  const auto all = fn::read_recording(path);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].channel, "cam.frame");
  EXPECT_EQ(static_cast<const fn_Image*>(all[0].message.get())->stamp.tick, 34u);
  EXPECT_DOUBLE_EQ(static_cast<const fn_Scalar*>(all[1].message.get())->value, 2.5);
  const std::string data = slurp(path);
  // Cut in the middle of a record: refused, naming the file and the offset.
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data.substr(0, data.size() / 2);
  std::string why = read_error(path);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("ends in the middle of the record at byte"), std::string::npos) << why;
  // A flipped byte inside the compressed chunk: refused, never a wrong message.
  std::string corrupt = data;
  const std::size_t zstd = corrupt.find("zstd");  // the chunk's compression, then its u64 length and the frame
  ASSERT_NE(zstd, std::string::npos);
  corrupt[zstd + 4 + 8 + 12] ^= 0x5a;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << corrupt;
  why = read_error(path);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_TRUE(why.find("CRC") != std::string::npos || why.find("decompress") != std::string::npos ||
              why.find("cut short") != std::string::npos || why.find("runs past") != std::string::npos)
      << why;
  std::remove(path.c_str());
}

// A writer killed mid-run: every whole chunk before the cut is still there.
TEST(Recording, AFileWithoutItsFooterKeepsItsWholeChunks) {
  const std::string path = ::testing::TempDir() + "/killed_" + std::to_string(::getpid()) + ".mcap";
  std::size_t first_chunk_end = 0;
  {
    fn::McapWriterOptions o;
    o.chunk_bytes = 1;  // a chunk per message
    fn::McapWriter w(path, o);
    const auto sc = w.add_schema("fn::Scalar", "omgidl", "module fn { struct Stamp { uint64 episode; uint32 tick; }; };");
    const auto ch = w.add_channel(sc, "a.count", "cdr");
    const std::uint8_t payload[4] = {1, 2, 3, 4};
    w.write(ch, 10, 10, payload, 4);
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    first_chunk_end = std::size_t(in.tellg());
    w.write(ch, 20, 20, payload, 4);
    w.write(ch, 30, 30, payload, 4);
  }
  const std::string data = slurp(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data.substr(0, first_chunk_end);
  std::vector<std::uint64_t> times;
  const fn::McapReadSummary s =
      fn::read_mcap(path, [&](const fn::McapMessageView& m) { times.push_back(m.log_time); }, true);
  EXPECT_FALSE(s.complete);
  EXPECT_NE(s.truncation.find("without its footer"), std::string::npos) << s.truncation;
  EXPECT_EQ(times, std::vector<std::uint64_t>{10});
  // Strict reading (what --replay does) refuses it and says why.
  try {
    fn::read_mcap(path, [](const fn::McapMessageView&) {});
    FAIL() << "a file without its footer was read as whole";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": ends at byte"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

// Recordings made before MCAP (FNREC1) still read; only MCAP is written.
TEST(Recording, TheOlderFormatStillReads) {
  const std::string path = ::testing::TempDir() + "/old_" + std::to_string(::getpid()) + ".fnrec";
  auto img = test_image();
  const std::vector<std::uint8_t> cdr = fn::to_cdr(fn::message_type<fn_Image>(), img.get());
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string channel = "cam.frame", type = "fn::Image";
  std::ofstream(path, std::ios::binary) << "FNREC1\n"
                                        << u32(std::uint32_t(channel.size())) << channel
                                        << u32(std::uint32_t(type.size())) << type
                                        << u32(std::uint32_t(cdr.size()))
                                        << std::string(cdr.begin(), cdr.end());
  const auto all = fn::read_recording(path);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].channel, "cam.frame");
  EXPECT_EQ(static_cast<const fn_Image*>(all[0].message.get())->stamp.tick, 34u);
  std::remove(path.c_str());
}

// `--replay /dev/zero` read for ever (the reader takes the whole file into memory).
TEST(Recording, ADeviceIsNotARecording) {
  try {
    fn::read_recording("/dev/zero");
    FAIL() << "/dev/zero was read as a recording";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos) << e.what();
  }
}

// `run --replay FIFO` hung: the format check read the FIFO before the regular-file check.
TEST(Recording, AFifoIsNotARecording) {
  const std::string path = ::testing::TempDir() + "/fifo_" + std::to_string(::getpid()) + ".mcap";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  try {
    fn::read_recording(path);
    FAIL() << "a FIFO was read as a recording";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

// A few kB of zstd chunks that decode to 378 MiB (each chunk within the 256 MiB
// chunk limit) are refused before replay holds them all.
TEST(Recording, ADecompressionBombIsRefused) {
  auto u32 = [](std::string& o, std::uint32_t v) { for (int i = 0; i < 4; ++i) o += char(v >> (8 * i)); };
  auto u64 = [](std::string& o, std::uint64_t v) { for (int i = 0; i < 8; ++i) o += char(v >> (8 * i)); };
  const std::vector<char> zeros(std::size_t(9 * 14) << 20, 0);  // 126 MiB of 9-byte records (opcode 0, length 0): skipped
  std::string frame(ZSTD_compressBound(zeros.size()), '\0');
  frame.resize(ZSTD_compress(frame.data(), frame.size(), zeros.data(), zeros.size(), 1));
  const std::string magic("\x89MCAP0\r\n", 8);
  std::string file = magic;
  file += char(0x01), u64(file, 8), u32(file, 0), u32(file, 0);  // header: empty profile and library
  for (int k = 0; k < 3; ++k) {
    std::string chunk;
    u64(chunk, 0), u64(chunk, 0), u64(chunk, zeros.size()), u32(chunk, 0);
    u32(chunk, 4), chunk += "zstd";
    u64(chunk, frame.size()), chunk += frame;
    file += char(0x06), u64(file, chunk.size()), file += chunk;
  }
  file += char(0x02), u64(file, 20), u64(file, 0), u64(file, 0), u32(file, 0);
  file += magic;
  const std::string path = ::testing::TempDir() + "/bomb_" + std::to_string(::getpid()) + ".mcap";
  std::ofstream(path, std::ios::binary) << file;
  ASSERT_LT(file.size(), 100000u);
  try {
    fn::read_recording(path);
    FAIL() << "a decompression bomb was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("decode to more than 256 MiB in all"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace

#include "feudalnav/framework/executor.hpp"

namespace {

TEST(Replay, ARecordedActorReplaysIntoTheGraphWithTheSameResults) {
  const std::string path = ::testing::TempDir() + "/replay_" + std::to_string(::getpid()) + ".mcap";
  auto g = fn::parse_graph(R"(
name: rec
max_ticks: 30
actors:
  src: {type: Counter, params: {jitter: 3}}
  acc: {type: Accumulator, clock: {every: 2}, params: {end_at: 20}}
connect:
  - src.count -> acc.value
)", "rec.yaml");
  fn::ExecutorOptions o;
  o.threads = 2;
  o.digest = true;
  o.record_path = path;
  std::vector<fn::EpisodeResult> original;
  {
    fn::Executor ex(g, o);
    original = ex.run(fn::make_episodes(3, 11));
  }
  // Replay the source with a *different* seed: only the recording can make
  // the accumulator see the same values.
  o.record_path.clear();
  o.replay_path = path;
  o.replay_actors = {"src"};
  fn::Executor replay(g, o);
  const auto replayed = replay.run(fn::make_episodes(3, 12));
  ASSERT_EQ(replayed.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(replayed[i].status, "ok") << replayed[i].error;
    EXPECT_EQ(replayed[i].numbers.at("acc.sum"), original[i].numbers.at("acc.sum"));
    EXPECT_EQ(replayed[i].digests.at("acc.sum"), original[i].digests.at("acc.sum"));
    EXPECT_EQ(replayed[i].digests.at("src.count"), original[i].digests.at("src.count"));
  }
  // A recording without the actor is refused with a clear message.
  o.replay_actors = {"acc"};
  std::remove(path.c_str());
  {
    fn::Recorder empty(path);
  }
  try {
    fn::Executor bad(g, o);
    FAIL() << "replay of an unrecorded actor accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holds no channel of actor 'acc'"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
