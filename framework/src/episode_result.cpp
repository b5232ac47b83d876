// An episode's result as one line of results.jsonl: the format `feudalnav run` writes and
// `feudalnav bench` and the Python module read.
#include <cstdio>
#include <sstream>

#include "feudalnav/framework/pipeline.hpp"

namespace fn {
namespace {

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o;
}

}  // namespace

std::string EpisodeResult::to_json() const {
  std::ostringstream o;
  char num[64];
  o << "{\"episode\":" << episode.id << ",\"seed\":" << episode.seed << ",\"spec\":\"" << json_escape(episode.spec)
    << "\",\"pipeline\":" << episode.pipeline << ",\"group\":\"" << json_escape(group) << "\",\"status\":\"" << status
    << "\",\"error\":\"" << json_escape(error) << "\",\"end_reason\":\"" << json_escape(end_reason)
    << "\",\"ticks\":" << ticks;
  o << ",\"numbers\":{";
  bool first = true;
  for (const auto& [k, v] : numbers) {
    std::snprintf(num, sizeof num, "%.17g", v);
    o << (first ? "" : ",") << "\"" << json_escape(k) << "\":" << num;
    first = false;
  }
  o << "},\"texts\":{";
  first = true;
  for (const auto& [k, v] : texts) {
    o << (first ? "" : ",") << "\"" << json_escape(k) << "\":\"" << json_escape(v) << "\"";
    first = false;
  }
  o << "},\"digests\":{";
  first = true;
  for (const auto& [k, v] : digests) {
    std::snprintf(num, sizeof num, "%016llx", static_cast<unsigned long long>(v));
    o << (first ? "" : ",") << "\"" << json_escape(k) << "\":\"" << num << "\"";
    first = false;
  }
  o << "},\"messages\":{";
  first = true;
  for (const auto& [k, v] : message_counts) {
    o << (first ? "" : ",") << "\"" << json_escape(k) << "\":" << v;
    first = false;
  }
  std::snprintf(num, sizeof num, "%.4f", wall_seconds);
  o << "},\"wall_seconds\":" << num << "}";
  return o.str();
}

}  // namespace fn
