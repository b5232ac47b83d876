#include "feudalnav/eval/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace fn::eval {

std::string BenchRecord::to_json() const {
  nlohmann::json j;
  j["graph"] = graph;
  j["episode"] = episode;
  j["category"] = category;
  j["seed"] = seed;
  j["status"] = status;
  j["error"] = error;
  j["end_reason"] = end_reason;
  j["ticks"] = ticks;
  j["numbers"] = numbers;
  j["texts"] = texts;
  j["wall_seconds"] = wall_seconds;
  return j.dump();  // doubles with 17 significant digits: they read back bit for bit
}

namespace {
BenchRecord parse_record(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line);
  BenchRecord r;
  r.graph = j.at("graph").get<std::string>();
  r.episode = j.at("episode").get<std::uint64_t>();
  r.category = j.at("category").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.status = j.at("status").get<std::string>();
  r.error = j.value("error", "");
  r.end_reason = j.value("end_reason", "");
  r.ticks = j.value("ticks", 0u);
  for (const auto& [k, v] : j.at("numbers").items())
    if (v.is_number()) r.numbers[k] = v.get<double>();
  for (const auto& [k, v] : j.at("texts").items()) r.texts[k] = v.get<std::string>();
  r.wall_seconds = j.value("wall_seconds", 0.0);
  return r;
}
}  // namespace

std::vector<BenchRecord> read_results(const std::string& path, bool repair) {
  std::vector<BenchRecord> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  std::size_t line_no = 0;
  for (std::size_t at = 0; at < complete;) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    ++line_no;
    at = end + 1;
    if (line.empty()) continue;
    try {
      out.push_back(parse_record(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a bench result (" + e.what() +
                               "); fix or remove that line to resume");
    }
  }
  if (repair && complete < text.size()) {
    in.close();
    std::filesystem::resize_file(path, complete);  // drop the torn line; its episode runs again
  }
  return out;
}

std::map<std::pair<std::string, std::uint64_t>, BenchRecord> latest_records(const std::vector<BenchRecord>& records) {
  std::map<std::pair<std::string, std::uint64_t>, BenchRecord> latest;
  for (const auto& r : records) latest[{r.graph, r.episode}] = r;
  return latest;
}

ResultsAppender::ResultsAppender(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write results file " + path + ": " + std::strerror(errno));
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::append(const BenchRecord& record) {
  const std::string line = record.to_json() + "\n";
  // One write() per line: a kill leaves whole lines, or a torn last line that
  // read_results() drops.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot write results file " + path_ + ": " + std::strerror(errno));
    done += std::size_t(n);
  }
}

}  // namespace fn::eval
