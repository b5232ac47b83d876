#include "feudalnav/framework/yaml_reader.hpp"

#include <filesystem>
#include <sstream>

#include "feudalnav/framework/graph.hpp"  // printable()

namespace fn {

SourceLocation YamlReader::at(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

void YamlReader::error(const YAML::Node& n, std::string message, std::string fix) {
  diagnostics_.push_back({at(n), std::move(message), std::move(fix)});
}

void YamlReader::check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& what) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) {
      error(it->first, "a key in " + what + " is not a name (a list or map used as a key)");
      continue;
    }
    const std::string k = it->first.Scalar();
    if (!known.count(k)) {
      std::string list;
      for (const auto& a : known) list += (list.empty() ? "" : ", ") + a;
      error(it->first, "unknown key '" + printable(k) + "' in " + what, "use one of: " + list);
    }
    if (!seen.insert(k).second) error(it->first, "duplicate key '" + printable(k) + "' in " + what, "remove one of them");
  }
}

void YamlReader::check_unique_keys(const YAML::Node& map, const std::string& what) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) {
      error(it->first, "a key in " + what + " is not a name (a list or map used as a key)");
      continue;
    }
    if (!seen.insert(it->first.Scalar()).second)
      error(it->first, "duplicate key '" + printable(it->first.Scalar()) + "' in " + what, "remove one of them");
  }
}

ParamValue YamlReader::param_value(const YAML::Node& n, const std::string& what) {
  ParamValue v;
  v.where = at(n);
  if (n.IsSequence()) {
    v.is_list = true;
    for (const auto& e : n) {
      if (!e.IsScalar()) error(e, what + ": a list may hold only scalars");
      else v.list.push_back(e.Scalar());
    }
  } else if (n.IsScalar()) {
    v.scalar = n.Scalar();
  } else if (n.IsNull()) {
    v.scalar = "";
  } else {
    error(n, what + " must be a scalar or a list", "write e.g. `beta: 0.7` or `size: [96, 128]`");
  }
  return v;
}

std::string resolve_beside(const std::string& path, const std::string& file) {
  if (path.empty() || file.empty()) return path;
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  if (dir.empty()) return path;  // the file is in the working directory: the same place
  std::error_code ec;
  const std::filesystem::path beside = (dir / p).lexically_normal();
  if (!std::filesystem::exists(beside, ec)) return path;
  // The file beside is the one the working directory names too (the file sits there): keep the
  // user's words, in messages and in what bench records.
  if (std::filesystem::exists(p, ec) && std::filesystem::equivalent(beside, p, ec)) return path;
  return beside.string();
}

ParamValue param_value_from_text(const std::string& text, SourceLocation where) {
  ParamValue v;
  v.where = std::move(where);
  if (!text.empty() && text.front() == '[' && text.back() == ']') {
    v.is_list = true;
    std::stringstream items(text.substr(1, text.size() - 2));
    for (std::string item; std::getline(items, item, ',');) {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      if (!item.empty()) v.list.push_back(item);
    }
  } else {
    v.scalar = text;
  }
  return v;
}

}  // namespace fn
