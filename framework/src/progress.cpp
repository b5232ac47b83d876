#include "feudalnav/framework/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace fn {

Progress::Progress(std::string label, long total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total < 1 ? 1 : total), tty_(::isatty(2)) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(long done, const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  if (!note.empty()) note_ = note;
  draw_locked(false);
}

void Progress::set_total(long total) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total < 1 ? 1 : total;
}

void Progress::advance(long by, const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += by;
  if (!note.empty()) note_ = note;
  draw_locked(false);
}

void Progress::print(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, tty_ ? "\r\033[K%s\n" : "%s\n", line.c_str());
  if (tty_) draw_locked(true);
}

void Progress::draw_locked(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const int tenth = int(10 * done_ / total_);
  if (!tty_ && tenth == last_tenth_ && !force) return;
  if (tty_ && !force && now - last_draw_ < std::chrono::milliseconds(200) && done_ < total_) return;
  last_draw_ = now;
  last_tenth_ = tenth;
  const double t = elapsed_seconds(), rate = t > 0 ? done_ / t : 0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0;
  char bar[21];
  const int filled = int(20 * done_ / total_);
  for (int i = 0; i < 20; ++i) bar[i] = i < filled ? '#' : '.';
  bar[20] = 0;
  std::fprintf(stderr, "%s%s [%s] %ld/%ld %s, %.1f/s, ETA %dm%02ds%s%s%s", tty_ ? "\r\033[K" : "", label_.c_str(), bar, done_,
               total_, unit_.c_str(), rate, int(eta) / 60, int(eta) % 60, note_.empty() ? "" : ", ", note_.c_str(),
               tty_ ? "" : "\n");
  std::fflush(stderr);
}

void Progress::finish(const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!note.empty()) note_ = note;
  draw_locked(true);
  const double t = elapsed_seconds();
  std::fprintf(stderr, "%s%s: done in %dm%02ds\n", tty_ ? "\n" : "", label_.c_str(), int(t) / 60, int(t) % 60);
}

}  // namespace fn
