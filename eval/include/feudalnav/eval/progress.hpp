// Progress of `feudalnav bench` on stderr: on a terminal one redrawn bar with
// the ETA and each graph's running success and SPL; otherwise (a log file, a
// cluster job) one plain line per finished episode.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "feudalnav/eval/results.hpp"

namespace fn::eval {

class BenchProgress {
 public:
  /// `graphs` in display order; `to_run` = episodes this process will run;
  /// `interactive` = draw a bar (stderr is a terminal).
  BenchProgress(std::vector<std::string> graphs, std::size_t to_run, bool interactive, bool quiet);
  /// A record that was already on disk (resumed): counts in the running scores.
  void add_previous(const BenchRecord& record);
  /// A record that just finished; `score` = count it in the running scores
  /// (false for an episode run again only to draw it).
  void add(const BenchRecord& record, bool score);
  /// Prints a line that must not be lost under the bar (failures, notes).
  void note(const std::string& line);
  /// Ends the bar with a newline.
  void finish();

 private:
  struct Score {
    int episodes = 0, successes = 0;
    double spl = 0;
  };
  void draw();
  std::string scores() const;
  std::vector<std::string> graphs_;
  std::map<std::string, Score> scores_;
  std::size_t to_run_, done_ = 0, failed_ = 0;
  bool interactive_, quiet_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_draw_{};
};

}  // namespace fn::eval
