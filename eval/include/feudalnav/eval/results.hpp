// OUT/results.jsonl of `feudalnav bench`: one JSON line per finished episode,
// appended and flushed as each completes, so that a killed run keeps every
// finished episode and the next run resumes after them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fn::eval {

struct BenchRecord {
  std::string graph;           ///< display name of the graph
  std::uint64_t episode = 0;   ///< index into the episode set (its interleaved list)
  std::string category;        ///< e.g. "straight_easy"
  std::uint64_t seed = 0;
  std::string status = "ok";   ///< "ok" or "failed"
  std::string error, end_reason;
  std::uint32_t ticks = 0;
  std::map<std::string, double> numbers;       ///< everything the actors reported
  std::map<std::string, std::string> texts;
  double wall_seconds = 0;

  std::string to_json() const;  ///< one line, no newline
};

/// Reads a results file. A last line without its newline (a write cut by a
/// kill) is ignored, and with `repair` cut from the file so that appending
/// starts on a clean line; any other unreadable line is an error naming the
/// file and line. A missing file reads as empty.
std::vector<BenchRecord> read_results(const std::string& path, bool repair);

/// The latest record of each (graph, episode): a re-run failure replaces the
/// earlier line.
std::map<std::pair<std::string, std::uint64_t>, BenchRecord> latest_records(const std::vector<BenchRecord>& records);

/// Appends records to a results file, one write and flush per line.
class ResultsAppender {
 public:
  explicit ResultsAppender(const std::string& path);
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;
  void append(const BenchRecord& record);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace fn::eval
