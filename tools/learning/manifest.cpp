// `feudalnav manifest DIR`: the manifest of trained models, made from the
// record each training command leaves beside its model (MODEL.pt.json): how
// it was made (command, data, seed), what it scored, how long it took and
// how big it is. Writes DIR/manifest.json and DIR/MANIFEST.md.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "cli/command.hpp"

namespace fn::tools {
namespace {

std::string score_of(const nlohmann::json& r) {
  char s[256] = "";
  if (r.contains("val") && r.at("val").contains("click_error_mean_px"))
    std::snprintf(s, sizeof s, "held-out click error %.0f px (median %.0f), %.0f %% in the demonstrated cell",
                  r.at("val").at("click_error_mean_px").get<double>(), r.at("val").at("click_error_median_px").get<double>(),
                  100 * r.at("val").at("same_cell").get<double>());
  else if (r.contains("spearman_val")) {
    const std::string self = r.value("spearman_val_model", std::string());
    std::string out = "held-out Spearman vs geodesic distance";
    if (r.at("spearman_val").contains(self)) {
      std::snprintf(s, sizeof s, " %.3f", r.at("spearman_val").at(self).at("mean").get<double>());
      out += s;
    }
    out += " (";
    bool first = true;
    for (const auto& [name, v] : r.at("spearman_val").items()) {
      if (name == self) continue;
      std::snprintf(s, sizeof s, "%s%s %.3f", first ? "" : ", ", name.c_str(), v.at("mean").get<double>());
      out += s, first = false;
    }
    out += ")";
    if (r.contains("alpha")) std::snprintf(s, sizeof s, "; alpha %.2f", r.at("alpha").get<double>()), out += s;
    return out;
  } else if (r.contains("val") && r.at("val").contains("same_choice"))
    std::snprintf(s, sizeof s, "held-out choice as the demonstrator's %.1f %% (commonest-choice guess %.1f %%)",
                  100 * r.at("val").at("same_choice").get<double>(), 100 * r.at("val").value("commonest_choice_guess", 0.0));
  return s;
}

int run_manifest(const std::vector<std::string>& argv) {
  std::string dir = "models";
  auto app = cli::make_app("manifest", "Writes DIR/manifest.json and DIR/MANIFEST.md from the models' training records.");
  app->add_option("dir", dir, "models directory")->capture_default_str();
  return cli::run("manifest", *app, argv, [&] {
    if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": no such directory");
    std::vector<std::filesystem::path> records;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".json" && e.path().stem().extension() == ".pt") records.push_back(e.path());
    std::sort(records.begin(), records.end());
    if (records.empty()) throw std::runtime_error(dir + ": no MODEL.pt.json training records");
    nlohmann::json all = nlohmann::json::object();
    std::string md =
        "# Trained models\n\nMade by `bash tools/train_all.sh` (the whole chain) or the command in each row; regenerate this file\n"
        "with `feudalnav manifest models`. Data: demonstrations by `feudalnav collect` (generated datasets stay out of git).\n\n"
        "| model | kind | command | data | seed | scores | training | size |\n|---|---|---|---|---|---|---|---|\n";
    double total_bytes = 0;
    for (const auto& p : records) {
      std::ifstream in(p);
      nlohmann::json r;
      try {
        r = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        throw std::runtime_error(p.string() + ": not valid JSON (" + e.what() + ")");
      }
      if (!r.is_object()) throw std::runtime_error(p.string() + ": not a training record (a JSON object)");
      const std::string model = p.stem().string();
      const double bytes = std::filesystem::exists(p.parent_path() / model) ? double(std::filesystem::file_size(p.parent_path() / model)) : 0;
      total_bytes += bytes;
      all[model] = r;
      // Each field the row reads, by name, before reading it.
      const std::pair<const char*, const char*> fields[] = {
          {"kind", "string"}, {"method", "string"}, {"variant", "string"}, {"command", "string"}, {"data", "string"},
          {"trajectories", "integer"}, {"frames", "integer"}, {"seed", "integer"}, {"training_seconds", "number"}};
      for (const auto& [key, type] : fields) {
        if (!r.contains(key)) continue;
        const auto& v = r[key];
        const bool ok = std::string(type) == "string" ? v.is_string() : std::string(type) == "integer"
                                                                             ? v.is_number_integer() && !(std::string(key) == "seed" && v.get<long long>() < 0)
                                                                             : v.is_number();
        if (!ok)
          throw std::runtime_error(p.string() + ": field '" + key + "' is " + v.type_name() + ", not a" +
                                   (std::string(type) == "integer" ? "n" : "") + " " + type +
                                   (std::string(key) == "seed" ? " (0 or more)" : ""));
      }
      // DAgger rounds the data holds (train waynet's record): each round's beta and learner.
      std::string data = r.value("data", std::string("?"));
      if (r.contains("dagger") && r["dagger"].is_array()) {
        std::string rounds;
        for (const auto& d : r["dagger"])
          if (d.is_object() && d.contains("beta") && d["beta"].is_number())
            rounds += (rounds.empty() ? "" : "; ") + std::string("beta ") + std::to_string(d["beta"].get<double>()).substr(0, 5) +
                      (d.contains("dagger") && d["dagger"].is_string() ? ", learner " + d["dagger"].get<std::string>() : "") +
                      (d.contains("takeover") && d["takeover"].is_number_integer() && d["takeover"].get<int>() > 0
                           ? ", takeover after " + std::to_string(d["takeover"].get<int>()) + " frames in place"
                           : "");
        if (!rounds.empty()) data += "; DAgger rounds: " + rounds;
      }
      char row[2048];
      try {
        const double secs = r.value("training_seconds", 0.0);
        std::snprintf(row, sizeof row, "| `%s` | %s%s | `%s` | %s (%d trajectories, %d frames) | %llu | %s | %dm%02ds | %.1f MB |\n",
                      model.c_str(), r.value("kind", std::string("?")).c_str(),
                      r.contains("method") ? (" " + r["method"].get<std::string>()).c_str()
                      : r.contains("variant") ? (" " + r["variant"].get<std::string>()).c_str() : "",
                      r.value("command", std::string("?")).c_str(), data.c_str(), r.value("trajectories", 0),
                      r.value("frames", 0), (unsigned long long)r.value("seed", 0ULL), score_of(r).c_str(), int(secs) / 60,
                      int(secs) % 60, bytes / 1e6);
      } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(p.string() + ": a field has the wrong type or is missing (" + e.what() + ")");
      }
      md += row;
    }
    char total[96];
    std::snprintf(total, sizeof total, "\n%zu models, %.1f MB in all.\n", records.size(), total_bytes / 1e6);
    md += total;
    std::ofstream(dir + "/manifest.json") << all.dump(2) << "\n";
    std::ofstream(dir + "/MANIFEST.md") << md;
    std::cout << md;
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("manifest", "write models/MANIFEST.md and manifest.json from the training records", run_manifest);
}  // namespace fn::tools
