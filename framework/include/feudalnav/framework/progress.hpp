// A progress bar for long commands (collect, cluster, train): on a terminal
// one redrawn line with the count, the rate, the ETA and a caller's note
// (the loss, say); otherwise one plain line per tenth of the work, so a log
// file stays short. Thread-safe: pipelines may report from their own threads.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace fn {

class Progress {
 public:
  /// `label` starts every line; `total` units of work; `unit` names them ("frames").
  Progress(std::string label, long total, std::string unit);
  /// Sets the done count and the note shown after it.
  void update(long done, const std::string& note = "");
  /// Changes the total (when it is known only once the work has started).
  void set_total(long total);
  /// Adds to the done count.
  void advance(long by, const std::string& note = "");
  /// A line that must not be lost under the bar.
  void print(const std::string& line);
  /// Ends the bar; prints the elapsed time.
  void finish(const std::string& note = "");
  double elapsed_seconds() const;

 private:
  void draw_locked(bool force);
  std::string label_, unit_, note_;
  long total_, done_ = 0;
  int last_tenth_ = -1;
  bool tty_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_draw_{};
};

}  // namespace fn
