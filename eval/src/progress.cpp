#include "feudalnav/eval/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace fn::eval {
namespace {
std::string duration(double seconds) {
  char buf[32];
  const long s = long(seconds + 0.5);
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}
}  // namespace

BenchProgress::BenchProgress(std::vector<std::string> graphs, std::size_t to_run, bool interactive, bool quiet)
    : graphs_(std::move(graphs)), to_run_(to_run), interactive_(interactive), quiet_(quiet) {}

void BenchProgress::add_previous(const BenchRecord& r) {
  if (r.status != "ok") return;
  Score& s = scores_[r.graph];
  ++s.episodes;
  s.successes += r.numbers.count("success") && r.numbers.at("success") > 0.5;
  s.spl += r.numbers.count("spl") ? r.numbers.at("spl") : 0.0;
}

std::string BenchProgress::scores() const {
  std::string out;
  char buf[160];
  for (const auto& g : graphs_) {
    const auto it = scores_.find(g);
    if (it == scores_.end() || it->second.episodes == 0) continue;
    const Score& s = it->second;
    std::snprintf(buf, sizeof buf, "%s%s %.1f%%/%.1f", out.empty() ? "" : " | ", g.c_str(), 100.0 * s.successes / s.episodes,
                  100.0 * s.spl / s.episodes);
    out += buf;
  }
  return out;
}

void BenchProgress::add(const BenchRecord& r, bool score) {
  ++done_;
  if (r.status != "ok") ++failed_;
  if (score) add_previous(r);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ ? elapsed / double(done_) * double(to_run_ - done_) : 0;
  if (interactive_) {
    if (quiet_) return;
    // Redraw at most 10 times a second: thousands of fast episodes must not flood the terminal.
    const auto now = std::chrono::steady_clock::now();
    if (done_ < to_run_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    draw();
    return;
  }
  if (quiet_ && r.status == "ok") return;
  char head[96];
  std::snprintf(head, sizeof head, "bench: [%zu/%zu] ", done_, to_run_);
  std::string line = head + r.graph + " episode " + std::to_string(r.episode) + " " + r.category + " " + r.status;
  if (r.status == "ok") {
    char buf[96];
    std::snprintf(buf, sizeof buf, " success=%g spl=%.3f", r.numbers.count("success") ? r.numbers.at("success") : 0.0,
                  r.numbers.count("spl") ? r.numbers.at("spl") : 0.0);
    line += buf;
  }
  std::cerr << line << "; ETA " << duration(eta) << "; " << scores() << "\n";
}

void BenchProgress::draw() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ ? elapsed / double(done_) * double(to_run_ - done_) : 0;
  const int width = 30;
  const int filled = to_run_ ? int(double(width) * double(done_) / double(to_run_)) : width;
  std::string bar = "[" + std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.') + "]";
  char buf[128];
  std::snprintf(buf, sizeof buf, " %zu/%zu ETA %s", done_, to_run_, duration(eta).c_str());
  std::string line = bar + buf + (failed_ ? " FAILED " + std::to_string(failed_) : std::string()) + "  " + scores();
  // A line wider than the terminal would wrap, and \r would then redraw only its tail.
  winsize ws{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 && line.size() >= ws.ws_col) line.resize(ws.ws_col - 1);
  std::cerr << "\r\033[K" << line << std::flush;
  drawn_ = true;
}

void BenchProgress::note(const std::string& line) {
  if (interactive_ && drawn_) std::cerr << "\r\033[K";
  std::cerr << line << "\n";
  if (interactive_ && drawn_ && !quiet_) draw();
}

void BenchProgress::finish() {
  if (interactive_ && !quiet_ && done_ > 0) {
    draw();
    std::cerr << "\n";
  }
  drawn_ = false;
}

}  // namespace fn::eval
