// NRNS / Habitat episode files: gzip JSON, written with zlib and nlohmann_json,
// read with strict validation (every error names the file, and the episode when known).
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/limits.hpp"

namespace fn::sim {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxInflated = std::size_t(kMaxEpisodeJsonBytes);

std::string gzip_bytes(const std::string& data, const std::string& path) {
  if (data.size() > 0xFFFFFFFFull) throw std::runtime_error(path + ": more than 4 GiB of episodes");
  z_stream zs{};
  if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error(path + ": zlib deflateInit2 failed");
  std::string out;
  out.resize(deflateBound(&zs, static_cast<uLong>(data.size())) + 64);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&zs, Z_FINISH);
  const std::size_t produced = zs.total_out;
  deflateEnd(&zs);
  if (rc != Z_STREAM_END) throw std::runtime_error(path + ": gzip compression failed");
  out.resize(produced);
  return out;
}

std::string gunzip_bytes(const std::string& in, const std::string& name) {
  if (in.size() < 2 || static_cast<unsigned char>(in[0]) != 0x1f || static_cast<unsigned char>(in[1]) != 0x8b)
    throw EpisodeFormatError(name + ": not a gzip file (episode files are gzip-compressed JSON, *.json.gz)");
  if (in.size() > 0xFFFFFFFFull) throw EpisodeFormatError(name + ": larger than 4 GiB; not an episode file");
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 16) != Z_OK) throw EpisodeFormatError(name + ": zlib inflateInit2 failed");
  std::string out;
  char buf[1 << 16];
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  int rc = Z_OK;
  while (true) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof buf;
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof buf - zs.avail_out);
    if (out.size() > kMaxInflated) {
      inflateEnd(&zs);
      throw EpisodeFormatError(name + ": decompressed size exceeds " + std::to_string(kMaxEpisodeJsonBytes >> 20) +
                               " MiB (a gzip bomb, or not an episode file)");
    }
    if (rc == Z_STREAM_END) {
      // Concatenated gzip members are legal; skip trailing zero padding.
      if (zs.avail_in == 0 || static_cast<unsigned char>(*zs.next_in) != 0x1f) break;
      inflateReset(&zs);
      continue;
    }
    if (rc == Z_OK) continue;
    if (rc == Z_BUF_ERROR && zs.avail_in == 0) {
      inflateEnd(&zs);
      throw EpisodeFormatError(name + ": truncated gzip data (the file ends before the compressed stream does)");
    }
    const std::string msg = zs.msg ? zs.msg : "error " + std::to_string(rc);
    inflateEnd(&zs);
    throw EpisodeFormatError(name + ": corrupt gzip data (" + msg + ")");
  }
  inflateEnd(&zs);
  return out;
}

/// What a SAX pass over the JSON found, before any of it is built in memory:
/// a parsed document costs up to ~100 bytes per value, so the value count and
/// the nesting depth bound the memory that parsing can take, and a bomb is
/// refused after reading only as far as the limit.
struct JsonBudget {
  bool syntax_error = false;
  std::string over;  ///< which limit the text exceeds, or ""
};

class JsonBudgetCounter {
 public:
  explicit JsonBudgetCounter(JsonBudget& budget) : b_(budget) {}
  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const std::string&) { return value(); }
  bool string(std::string&) { return value(); }
  bool binary(json::binary_t&) { return value(); }
  bool key(std::string&) { return true; }
  bool start_object(std::size_t) { return open(); }
  bool start_array(std::size_t) { return open(); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
    b_.syntax_error = true;
    return false;
  }

 private:
  bool value() {
    if (++values_ <= kMaxEpisodeJsonValues) return true;
    b_.over = "more than " + std::to_string(kMaxEpisodeJsonValues) + " JSON values";
    return false;
  }
  bool open() {
    if (++depth_ > kMaxEpisodeJsonDepth) {
      b_.over = "JSON nested deeper than " + std::to_string(kMaxEpisodeJsonDepth) + " levels";
      return false;
    }
    return value();
  }
  bool close() {
    --depth_;
    return true;
  }
  JsonBudget& b_;
  std::uint64_t values_ = 0;
  int depth_ = 0;
};

JsonBudget measure_json(const std::string& text) {
  JsonBudget budget;
  JsonBudgetCounter counter(budget);
  json::sax_parse(text, &counter);
  return budget;
}

/// A scene_id that is a relative path to a file beside the episode file (what
/// gen-episodes writes) becomes that path, so that a set runs from any
/// directory; any other id is kept (generated houses, ids relative to the
/// working directory as Habitat's data/scene_datasets/..., absolute paths).
std::string resolve_scene_id(const std::string& id, const std::string& episode_file) {
  if (id.empty() || id.rfind("gen:", 0) == 0 || std::filesystem::path(id).is_absolute()) return id;
  const std::filesystem::path dir = std::filesystem::path(episode_file).parent_path();
  if (dir.empty()) return id;
  const std::filesystem::path beside = (dir / id).lexically_normal();
  std::error_code ec;
  return std::filesystem::is_regular_file(beside, ec) ? beside.string() : id;
}

/// Python's json module writes NaN / Infinity / -Infinity literally; JSON does
/// not allow them. Turn them into null outside strings so the validator can name the episode.
std::string nonfinite_to_null(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  bool in_str = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (in_str) {
      out += c;
      if (c == '\\' && i + 1 < s.size()) out += s[++i];
      else if (c == '"') in_str = false;
      continue;
    }
    if (c == '"') {
      in_str = true;
      out += c;
      continue;
    }
    auto match = [&](const char* w) { return s.compare(i, std::char_traits<char>::length(w), w) == 0; };
    if (match("-Infinity")) { out += "null"; i += 8; continue; }
    if (match("Infinity")) { out += "null"; i += 7; continue; }
    if (match("NaN")) { out += "null"; i += 2; continue; }
    out += c;
  }
  return out;
}

json vec_json(const float* v, int n) {
  json a = json::array();
  for (int k = 0; k < n; ++k) a.push_back(v[k]);
  return a;
}

template <int N>
Eigen::Matrix<float, N, 1> read_vec(const json& parent, const char* key, const std::string& where) {
  if (!parent.contains(key)) throw EpisodeFormatError(where + ": missing \"" + key + "\"");
  const json& a = parent.at(key);
  if (!a.is_array() || a.size() != static_cast<std::size_t>(N))
    throw EpisodeFormatError(where + ": \"" + key + "\" must be an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<float, N, 1> v;
  for (int k = 0; k < N; ++k) {
    const json& x = a[static_cast<std::size_t>(k)];
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw EpisodeFormatError(where + ": \"" + key + "\"[" + std::to_string(k) + "] is not a finite number");
    // Positions are metres and rotations unit quaternions: either beyond 1e5 is a corrupt file,
    // and would overflow float on the way to the renderer.
    if (!coordinate_ok(x.get<double>()))
      throw EpisodeFormatError(where + ": \"" + key + "\"[" + std::to_string(k) + "] = " + x.dump() +
                               " is beyond the largest coordinate, 1e5");
    v[k] = x.get<float>();
  }
  return v;
}

}  // namespace

void write_episodes(const std::string& path, const std::vector<Episode>& episodes) {
  json arr = json::array();
  for (const Episode& e : episodes) {
    json j;
    j["episode_id"] = e.episode_id;
    j["scene_id"] = e.scene_id;
    j["start_position"] = vec_json(e.start_position.data(), 3);
    j["start_rotation"] = vec_json(e.start_rotation.data(), 4);
    j["goals"] = json::array({json{{"position", vec_json(e.goal_position.data(), 3)},
                                   {"rotation", vec_json(e.goal_rotation.data(), 4)}}});
    j["length_shortest"] = e.length_shortest;
    json info;
    info["geodesic_distance"] = e.length_shortest;
    if (std::isfinite(e.euclidean_distance)) info["euclidean_distance"] = e.euclidean_distance;
    if (std::isfinite(e.heading_difference_deg)) info["heading_difference_deg"] = e.heading_difference_deg;
    if (e.follower_actions >= 0) info["follower_actions"] = e.follower_actions;
    if (e.category) {
      info["path_type"] = path_type_name(e.category->path_type);
      info["difficulty"] = difficulty_name(e.category->difficulty);
    }
    j["info"] = info;
    arr.push_back(std::move(j));
  }
  const std::string gz = gzip_bytes(json{{"episodes", arr}}.dump(), path);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f.write(gz.data(), static_cast<std::streamsize>(gz.size()));
  if (!f) throw std::runtime_error(path + ": write failed");
}

std::string category_episode_file(const std::string& dir, const Category& category) {
  return (std::filesystem::path(dir) / (category.name() + ".json.gz")).string();
}

std::vector<Episode> read_episodes(const std::string& path) {
  try {
    check_regular_file(path, kMaxEpisodeFileBytes, "episode file");
  } catch (const std::runtime_error& e) {
    throw EpisodeFormatError(e.what());
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw EpisodeFormatError(path + ": cannot open episode file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_episodes(ss.str(), path);
}

std::vector<Episode> parse_episodes(const std::string& bytes, const std::string& name) {
  std::string text = gunzip_bytes(bytes, name);
  JsonBudget budget = measure_json(text);
  if (budget.syntax_error && budget.over.empty()) {
    text = nonfinite_to_null(text);  // NaN / Infinity written by Python
    budget = measure_json(text);
  }
  if (!budget.over.empty()) throw EpisodeFormatError(name + ": " + budget.over + " (an episode file's limit)");
  if (budget.syntax_error) throw EpisodeFormatError(name + ": not valid JSON");
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) throw EpisodeFormatError(name + ": not valid JSON");
  if (!root.is_object() || !root.contains("episodes") || !root.at("episodes").is_array())
    throw EpisodeFormatError(name + ": expected an object with an \"episodes\" array");
  std::vector<Episode> out;
  std::size_t index = 0;
  for (const json& j : root.at("episodes")) {
    std::string where = name + ": episode #" + std::to_string(index);
    if (!j.is_object()) throw EpisodeFormatError(where + " is not an object");
    Episode e;
    if (!j.contains("episode_id")) throw EpisodeFormatError(where + ": missing \"episode_id\"");
    const json& id = j.at("episode_id");
    if (id.is_string()) e.episode_id = id.get<std::string>();
    else if (id.is_number_integer()) e.episode_id = std::to_string(id.get<long long>());
    else throw EpisodeFormatError(where + ": \"episode_id\" must be a string or an integer");
    where = name + ": episode " + e.episode_id;
    if (!j.contains("scene_id") || !j.at("scene_id").is_string())
      throw EpisodeFormatError(where + ": missing or non-string \"scene_id\"");
    e.scene_id = resolve_scene_id(j.at("scene_id").get<std::string>(), name);
    e.start_position = read_vec<3>(j, "start_position", where);
    e.start_rotation = read_vec<4>(j, "start_rotation", where);
    if (!(e.start_rotation.norm() > 1e-6f)) throw EpisodeFormatError(where + ": \"start_rotation\" is a zero quaternion");
    if (!j.contains("goals") || !j.at("goals").is_array() || j.at("goals").empty() || !j.at("goals")[0].is_object())
      throw EpisodeFormatError(where + ": \"goals\" must be a non-empty array of objects");
    const json& g = j.at("goals")[0];
    e.goal_position = read_vec<3>(g, "position", where + " goal 0");
    if (g.contains("rotation") && !g.at("rotation").is_null()) {
      e.goal_rotation = read_vec<4>(g, "rotation", where + " goal 0");
      if (!(e.goal_rotation.norm() > 1e-6f)) throw EpisodeFormatError(where + ": goal rotation is a zero quaternion");
    }
    // NRNS files carry length_shortest; Habitat PointNav-style files only info.geodesic_distance.
    const json* ls = nullptr;
    if (j.contains("length_shortest")) ls = &j.at("length_shortest");
    else if (j.contains("info") && j.at("info").is_object() && j.at("info").contains("geodesic_distance"))
      ls = &j.at("info").at("geodesic_distance");
    if (!ls) throw EpisodeFormatError(where + ": missing \"length_shortest\"");
    if (!ls->is_number() || !std::isfinite(ls->get<double>()) || ls->get<double>() < 0)
      throw EpisodeFormatError(where + ": \"length_shortest\" is not a finite non-negative number");
    e.length_shortest = ls->get<float>();
    if (j.contains("info") && j.at("info").is_object()) {
      const json& info = j.at("info");
      auto num = [&](const char* k, float& dst) {
        if (info.contains(k) && info.at(k).is_number()) dst = info.at(k).get<float>();
      };
      num("euclidean_distance", e.euclidean_distance);
      num("heading_difference_deg", e.heading_difference_deg);
      if (info.contains("follower_actions") && info.at("follower_actions").is_number_integer())
        e.follower_actions = info.at("follower_actions").get<int>();
      if (info.contains("path_type") && info.contains("difficulty") && info.at("path_type").is_string() &&
          info.at("difficulty").is_string()) {
        for (const Category& c : all_categories())
          if (info.at("path_type") == path_type_name(c.path_type) && info.at("difficulty") == difficulty_name(c.difficulty))
            e.category = c;
      }
    }
    out.push_back(std::move(e));
    ++index;
  }
  return out;
}

}  // namespace fn::sim
