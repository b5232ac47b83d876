// `feudalnav calibrate-matcher`: precision and recall of the goal matcher's
// "goal seen" (confidence > beta) against the truth "goal within 1 m and in
// view" on train-house episodes (learning/include/feudalnav/learning/matcher_calibration.hpp),
// the curve as a PNG, the chosen beta as JSON, and optionally written into
// graph files' GoalMatcher parameters.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "feudalnav/learning/matcher_calibration.hpp"
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/eval/gnuplot.hpp"

namespace fn::tools {
namespace {

/// Sets the GoalMatcher's beta where a graph file writes it, at the position the YAML parser
/// gives that value: comments and layout stay as they were. A graph that extends another takes
/// its beta from there, so it is refused, naming the file to write instead. Returns the count set.
int write_beta(const std::string& file, double beta) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read graph file " + file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file + ": not a graph file (" + e.msg + "); `feudalnav validate " + file + "` says more");
  }
  char value[32];
  std::snprintf(value, sizeof value, "%.2f", beta);
  std::vector<std::pair<std::size_t, std::size_t>> spans;  // [position, length) of each beta value
  if (root.IsMap() && root["actors"] && root["actors"].IsMap())
    for (const auto& actor : root["actors"]) {
      const YAML::Node body = actor.second;
      if (!body.IsMap() || !body["type"] || body["type"].Scalar() != "GoalMatcher") continue;
      const YAML::Node params = body["params"];
      if (!params || !params.IsMap() || !params["beta"] || !params["beta"].IsScalar()) continue;
      const YAML::Node b = params["beta"];
      const std::size_t pos = std::size_t(b.Mark().pos);
      if (b.Mark().pos < 0 || text.compare(pos, b.Scalar().size(), b.Scalar()) != 0)
        throw std::runtime_error(file + ":" + std::to_string(b.Mark().line + 1) + ": the GoalMatcher's beta is not a plain number; write it as e.g. `beta: 0.7`");
      spans.emplace_back(pos, b.Scalar().size());
    }
  if (spans.empty()) {
    if (root.IsMap() && root["extends"] && root["extends"].IsScalar())
      throw std::runtime_error(file + " takes its GoalMatcher's beta from the graph it extends (" + root["extends"].Scalar() +
                               "): give that file to --write-graphs");
    throw std::runtime_error(file + " has no GoalMatcher with a beta parameter to set");
  }
  std::sort(spans.rbegin(), spans.rend());
  for (const auto& [pos, length] : spans) text.replace(pos, length, value);
  const std::string tmp = file + ".calibrating";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, file);
  return int(spans.size());
}

std::string write_curve_png(const calibration::MatcherCalibration& cal, const std::string& dir) {
  const std::string data = dir + "/pr_curve.tsv", script = dir + "/pr_curve.gp";
  {
    std::ofstream d(data);
    d << "# threshold precision recall f1\n";
    for (const auto& p : cal.curve) d << p.threshold << "\t" << p.precision << "\t" << p.recall << "\t" << p.f1 << "\n";
  }
  std::ofstream g(script);
  g << "set terminal pngcairo size 900,420 font 'sans,10'\nset output " << eval::gnuplot_quoted(dir + "/pr_curve.png") << "\n"
    << "set multiplot layout 1,2 title " << eval::gnuplot_quoted("Goal matcher: goal within 1 m and in view (" +
                                                             std::to_string(cal.positives) + " of " +
                                                             std::to_string(cal.samples.size()) + " views)")
    << "\nset grid\nset key bottom left\nset xlabel 'recall'\nset ylabel 'precision'\nset xrange [0:1]\nset yrange [0:1.02]\n"
    << "plot " << eval::gnuplot_quoted(data) << " using 3:2 with linespoints pt 7 ps 0.4 title 'threshold sweep', '-' using 1:2 with points pt 9 ps 2 title "
    << eval::gnuplot_quoted("beta = " + std::to_string(cal.best.threshold).substr(0, 4)) << "\n"
    << cal.best.recall << " " << cal.best.precision << "\ne\n"
    << "set xlabel 'threshold (beta)'\nset ylabel ''\nset key top right\n"
    << "plot " << eval::gnuplot_quoted(data) << " using 1:2 with lines lw 2 title 'precision', '' using 1:3 with lines lw 2 title 'recall', "
    << "'' using 1:4 with lines lw 2 dt 2 title 'F1'\nunset multiplot\n";
  g.close();
  return eval::run_gnuplot(script);
}

/// The second cue's curves (whole-view similarity, over path and random
/// views), one a gate on the goal image's keypoints: the best F1 and the
/// lowest threshold of at least `precision`, the view threshold (GoalMatcher
/// view_threshold) of the first gate. Written to OUT/view_cue.json.
void view_report(const calibration::MatcherCalibration& cal, const std::vector<int>& gates, double precision,
                 const std::string& out) {
  std::ofstream j(out + "/view_cue.json");
  j << "{\"gates\":[";
  double chosen = -1;
  std::cout << "\nView cue (whole-view similarity), over goal images with at most N keypoints:\n"
            << "| N | views | positives | best F1 at | precision | recall | F1 | precision >= " << precision
            << " from | recall there |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t g = 0; g < gates.size(); ++g) {
    int views = 0, positives = 0;
    for (const auto& s : cal.samples)
      if (s.goal_keypoints <= gates[g]) ++views, positives += s.positive;
    const auto curve = calibration::view_precision_recall(cal.samples, gates[g]);
    calibration::CurvePoint best = curve.front(), precise{-1, 0, 0, 0};
    for (const auto& p : curve) {
      if (p.f1 > best.f1) best = p;
      if (precise.threshold < 0 && p.precision >= precision && p.recall > 0) precise = p;
    }
    std::printf("| %d | %d | %d | %.2f | %.3f | %.3f | %.3f | %s | %.3f |\n", gates[g], views, positives, best.threshold,
                best.precision, best.recall, best.f1,
                precise.threshold < 0 ? "never" : std::to_string(precise.threshold).substr(0, 4).c_str(), precise.recall);
    if (g == 0) chosen = precise.threshold;
    j << (g ? "," : "") << "{\"max_goal_keypoints\":" << gates[g] << ",\"views\":" << views << ",\"positives\":" << positives
      << ",\"best\":[" << best.threshold << "," << best.precision << "," << best.recall << "],\"precise\":["
      << precise.threshold << "," << precise.precision << "," << precise.recall << "],\"curve\":[";
    for (std::size_t i = 0; i < curve.size(); ++i)
      j << (i ? "," : "") << "[" << curve[i].threshold << "," << curve[i].precision << "," << curve[i].recall << "]";
    j << "]}";
  }
  j << "],\"precision\":" << precision << ",\"view_threshold\":" << chosen << "}\n";
  std::cout << "view threshold (GoalMatcher view_threshold, the lowest of precision >= " << precision << "): "
            << (chosen < 0 ? std::string("none") : std::to_string(chosen).substr(0, 4)) << "\n";
}

int run_calibrate(const std::vector<std::string>& argv) {
  calibration::MatcherCalibrationConfig c;
  std::string out = "results/calibrate-matcher";
  std::vector<std::string> graphs;
  auto app = cli::make_app("calibrate-matcher",
                           "Calibrates the goal matcher's beta: every view along the shortest paths of NRNS\n"
                           "episodes on train houses is matched against its goal image; a view is a positive\n"
                           "when the goal is within 1 m and in view (heading within half the field of view).\n"
                           "Writes OUT/calibration.json, OUT/pr_curve.png and, with --write-graphs, the chosen\n"
                           "beta (highest F1) into those graphs' GoalMatcher, where each writes it (the graphs that\n"
                           "extend graphs/feudalnav.yaml take it from there).");
  app->add_option("--split", c.split, "house split to calibrate on")->capture_default_str();
  cli::integer(*app, "--houses", c.houses, "first houses of the split")->capture_default_str();
  cli::integer(*app, "--per-category", c.per_category, "episodes per category per house")->capture_default_str();
  app->add_option("--detector", c.detector, "orb, akaze or sift")->capture_default_str();
  cli::integer(*app, "--fast-threshold", c.fast_threshold, "ORB's FAST corner threshold (lower: fainter corners)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cli::number(*app, "--half-inliers", c.half_inliers, "GoalMatcher.half_inliers (confidence scale)")->capture_default_str();
  cli::integer(*app, "--width", c.width, "image width")->capture_default_str();
  cli::integer(*app, "--height", c.height, "image height")->capture_default_str();
  cli::seed(*app, c.seed, "episode seed");
  cli::integer(*app, "--random-views", c.random_views,
               "views per episode from random places of the house (negatives for the view cue)")->capture_default_str();
  std::vector<int> gates{1000000, 300, 150};
  double view_precision = 0.8;
  cli::number(*app, "--view-precision", view_precision,
              "the view threshold is the lowest whose precision over the first gate's views reaches this")->capture_default_str();
  app->add_option("--view-gates", gates,
                  "report the view cue's curve over goal images with at most this many keypoints")->delimiter(',')->capture_default_str();
  cli::out(*app, out, "output directory");
  app->add_option("--write-graphs", graphs, "graph files whose GoalMatcher beta to set")->delimiter(',');
  return cli::run("calibrate-matcher", *app, argv, [&] {
    std::filesystem::create_directories(out);
    const bool tty = ::isatty(2);
    const auto cal = calibration::calibrate_matcher(c, [tty](int done, int total) {
      if (tty) std::cerr << "\rcalibrate-matcher: episode " << done << "/" << total << std::flush;
      else if (done % std::max(1, total / 10) == 0 || done == total)
        std::cerr << "calibrate-matcher: episode " << done << "/" << total << "\n";
    });
    if (tty) std::cerr << "\n";
    if (cal.positives == 0) throw std::runtime_error("no view had the goal within 1 m and in view: use more episodes");
    int near_depth = 0, seen_positives = 0;
    for (const auto& s : cal.samples)
      if (s.positive && s.confidence > cal.best.threshold) ++seen_positives, near_depth += s.depth > 0 && s.depth <= 1.0f;
    {
      std::ofstream j(out + "/calibration.json");
      j << "{\"detector\":\"" << c.detector << "\",\"half_inliers\":" << c.half_inliers << ",\"split\":\"" << c.split
        << "\",\"houses\":" << c.houses << ",\"views\":" << cal.samples.size() << ",\"positives\":" << cal.positives
        << ",\"beta\":" << cal.best.threshold << ",\"precision\":" << cal.best.precision << ",\"recall\":" << cal.best.recall
        << ",\"f1\":" << cal.best.f1 << ",\"seen_positives_with_depth_le_1m\":" << near_depth << ",\"seen_positives\":"
        << seen_positives << ",\"curve\":[";
      for (std::size_t i = 0; i < cal.curve.size(); ++i)
        j << (i ? "," : "") << "[" << cal.curve[i].threshold << "," << cal.curve[i].precision << "," << cal.curve[i].recall << "]";
      j << "]}\n";
    }
    std::cout << "| beta | precision | recall | F1 |\n|---|---|---|---|\n";
    for (const auto& p : cal.curve)
      if (int(std::lround(p.threshold * 100)) % 10 == 0 || p.threshold == cal.best.threshold)
        std::printf("| %.2f%s | %.3f | %.3f | %.3f |\n", p.threshold, p.threshold == cal.best.threshold ? " (chosen)" : "",
                    p.precision, p.recall, p.f1);
    std::cout << cal.samples.size() << " views, " << cal.positives << " positives; beta = " << cal.best.threshold
              << "; of the positives seen at beta, " << near_depth << " of " << seen_positives
              << " have depth <= 1 m at the matched centre (the paper's stop rule)\n";
    view_report(cal, gates, view_precision, out);
    const std::string why = write_curve_png(cal, out);
    std::cout << (why.empty() ? "wrote " + out + "/pr_curve.png" : "no chart: " + why) << "\n";
    for (const auto& g : graphs) std::cout << "set beta " << cal.best.threshold << " in " << g << " (" << counted(std::size_t(write_beta(g, cal.best.threshold)), "goal matcher") << ")\n";
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("calibrate-matcher", "calibrate the goal matcher's beta on train houses (precision/recall PNG)",
                  run_calibrate);
}  // namespace fn::tools
