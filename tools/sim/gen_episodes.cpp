// `feudalnav gen-episodes`: the NRNS-protocol image-goal test episodes of a split,
// one NRNS/Habitat file per category: OUT/{path_type}_{difficulty}.json.gz.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_checks.hpp"
#include "feudalnav/sim/scene_io.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Scene specs listed one per line in `path` ('#' starts a comment); relative
/// file paths are taken relative to the list's own directory.
std::vector<std::string> read_scene_list(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fn::tools::UsageError("--scenes: cannot read " + path);
  std::vector<std::string> specs;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b == std::string::npos) continue;
    std::string spec = line.substr(b, e - b + 1);
    if (spec.rfind("gen:", 0) != 0 && std::filesystem::path(spec).is_relative())
      spec = (std::filesystem::path(path).parent_path() / spec).lexically_normal().string();
    specs.push_back(spec);
    if (number > 100000) throw fn::tools::UsageError("--scenes: " + path + " has more than 100000 lines");
  }
  if (specs.empty()) throw fn::tools::UsageError("--scenes: " + path + " lists no scene");
  return specs;
}

/// The scene_id stored for a spec: generated houses by their dataset name, a
/// file by its path relative to the episode directory, so that the set runs
/// from any working directory (the reader resolves it against the file's directory).
std::string stored_scene_id(const std::string& spec, const std::filesystem::path& out) {
  if (spec.rfind("gen:", 0) == 0) return fn::sim::scene_id_for(spec);
  std::error_code ec;
  const std::filesystem::path rel =
      std::filesystem::relative(std::filesystem::absolute(spec), std::filesystem::absolute(out), ec);
  return ec || rel.empty() ? std::filesystem::absolute(spec).lexically_normal().string() : rel.string();
}

/// `--floor` as a height, or nullopt for floors, all and lowest.
std::optional<float> floor_height(const std::string& floor_arg) {
  if (floor_arg == "floors" || floor_arg == "all" || floor_arg == "lowest") return std::nullopt;
  char* end = nullptr;
  const float y = std::strtof(floor_arg.c_str(), &end);
  if (floor_arg.empty() || *end != '\0' || !std::isfinite(y))
    throw fn::tools::UsageError("--floor: '" + floor_arg + "' is not floors, all, lowest or a height in metres");
  return y;
}

/// The storeys of a scene that `--floor` asks for, as heights (one grid each).
std::vector<float> chosen_storeys(const std::vector<fn::sim::FloorLevel>& levels, const std::string& floor_arg,
                                  const std::string& spec) {
  if (levels.empty()) return {0.0f};  // nothing to tell apart: the lowest-floor grid
  std::vector<float> ys;
  if (floor_arg == "floors") {
    for (const auto& l : fn::sim::default_floors(levels)) ys.push_back(l.y);
  } else if (floor_arg == "all") {
    for (const auto& l : levels) ys.push_back(l.y);
  } else if (floor_arg == "lowest") {
    ys.push_back(levels.front().y);
  } else {
    const float y = *floor_height(floor_arg);
    const auto nearest = std::min_element(levels.begin(), levels.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.y - y) < std::abs(b.y - y);
    });
    if (std::abs(nearest->y - y) > 1.0f)
      std::fprintf(stderr, "%s: no level within 1 m of --floor %s; using the nearest, at %.2f m\n", spec.c_str(),
                   floor_arg.c_str(), nearest->y);
    ys.push_back(nearest->y);
  }
  return ys;
}

int run_gen_episodes(const std::vector<std::string>& argv) {
  std::string split = "test", scene_list, out_arg, protocol_name = "paper", floor_arg = "floors", walkable = "rays";
  std::vector<std::string> scenes;
  int per_category = 1000, houses = 0, max_paths = 20000;
  long long seed = 0;
  double cell = 0.05, floor_band = 0;
  namespace cli = fn::tools::cli;
  auto app = cli::make_app(
      "gen-episodes",
      "Generates image-goal test episodes with the NRNS protocol (docs/sim-navigation.md) on every house of a\n"
      "split and writes OUT/{straight,curved}_{easy,medium,hard}.json.gz in the NRNS/Habitat format.\n"
      "--per-category is the total per category over all houses, shared evenly; what a house cannot\n"
      "give (a small house has few long straight paths) is carried over to the next houses.\n"
      "--protocol paper (default): straight if geodesic/euclid < 1.2 and heading change < 45 deg,\n"
      "difficulty by euclidean distance [1.5,3), [3,5), [5,10) m. --protocol code: the NRNS code's\n"
      "<= 35 deg and difficulty by geodesic distance < 3, [3,5), >= 5 m. Progress goes to stderr.\n"
      "A scene file is stored as its path relative to OUT, so the set runs from any directory.\n"
      "Each storey of a multi-storey scene gets its own grid and episodes (start and goal on one\n"
      "floor); --floor picks them: floors (every level with a ceiling over it), all (roofs and\n"
      "terraces too), lowest, or a height in metres (the level nearest it). `topdown --levels`\n"
      "lists a scene's levels.");
  app->add_option("--split", split, "train, val or test (not used with --scene or --scenes)");
  app->add_option("--scene", scenes, "a scene spec or file instead of a split (e.g. gen:test/3, house.glb); repeat it "
                  "for a set over several scenes");
  app->add_option("--scenes", scene_list, "a file listing scene specs, one per line, instead of a split");
  cli::out(*app, out_arg, "output directory (default data/episodes/<split>)");
  cli::integer(*app, "--per-category", per_category, "episodes per category over all houses");
  app->add_option("--seed", seed, "random seed")->check(cli::Integer);
  app->add_option("--protocol", protocol_name, "paper or code");
  cli::integer(*app, "--houses", houses, "use only the first N houses of the split (0 = all)");
  cli::integer(*app, "--max-paths", max_paths, "start/goal paths tried per house at most");
  cli::number(*app, "--cell", cell, "navigation grid cell size, metres")->check(cli::number_in(0, 1, true));
  app->add_option("--floor", floor_arg, "storeys that get episodes: floors, all, lowest, or a height in metres");
  app->add_option("--floor-band", floor_band,
                  "stand only on surfaces within this height of each storey's floor, metres (0.2: the walking surface "
                  "only, without furniture tops and raised terraces; run the episodes with sim.floor_band the same). "
                  "Default: the storey's surfaces within 1 m, and on a one-storey scene the lowest surface with head room")
      ->check(CLI::Range(0.01, 10.0));
  app->add_option("--walkable", walkable,
                  "where walkable surfaces and obstacles come from: rays (the default, as the bundled sets) or recast "
                  "(Recast's heightfield of every triangle, whatever its winding; run the episodes with "
                  "sim.walkable=recast). Scenes given by --scene or --scenes are checked as topdown --check does")
      ->check(CLI::IsMember({"rays", "recast"}));
  int spread_from = 0;
  cli::integer(*app, "--spread-from", spread_from,
               "a set of fewer than N per category is made as the N-per-category set and thinned evenly, so that a "
               "small set samples every house and is a subset of the large one (0 = off)");
  bool drop_repeats = false;
  app->add_flag("--drop-repeats", drop_repeats,
                "drop a path's second episode when it starts where the first does (its first 10 follower actions "
                "were all turns: the same start and goal, another heading; about 9 % of the protocol's episodes)");
  return cli::run("gen-episodes", *app, argv, [&] {
    fn::sim::EpisodeProtocol protocol;
    try {
      protocol = fn::sim::EpisodeProtocol::from_name(protocol_name);
    } catch (const std::exception& e) {
      throw fn::tools::UsageError(e.what());
    }
    protocol.drop_repeated_starts = drop_repeats;
    floor_height(floor_arg);  // a bad --floor is refused before any scene is loaded
    std::vector<std::string> specs = scenes;
    if (!scene_list.empty()) {
      const std::vector<std::string> listed = read_scene_list(scene_list);
      specs.insert(specs.end(), listed.begin(), listed.end());
    }
    if (specs.empty()) {
      try {
        specs = fn::sim::list_scene_specs(split);
      } catch (const std::exception& e) {
        throw fn::tools::UsageError(std::string("--split: ") + e.what());
      }
    }
    if (houses < 0) throw fn::tools::UsageError("--houses must be positive");
    if (houses > 0 && static_cast<std::size_t>(houses) < specs.size()) specs.resize(static_cast<std::size_t>(houses));
    if (per_category <= 0) throw fn::tools::UsageError("--per-category must be positive");
    if (spread_from < 0) throw fn::tools::UsageError("--spread-from must be 0 (off) or a per-category count");
    const int wanted = per_category;  // what is written; the generation may make more to thin from
    if (spread_from > per_category) per_category = spread_from;
    fn::sim::NavGridConfig grid_cfg;
    grid_cfg.cell_size = static_cast<float>(cell);
    if (floor_band > 0) grid_cfg.floor_band = static_cast<float>(floor_band), grid_cfg.band_every_storey = true;
    grid_cfg.surface = fn::sim::parse_walkable_surface(walkable);
    const bool own_scenes = !scenes.empty() || !scene_list.empty();
    const std::filesystem::path out = !out_arg.empty() ? std::filesystem::path(out_arg)
                                                       : std::filesystem::path("data/episodes") / split;
    std::array<std::vector<fn::sim::Episode>, 6> by_cat;
    std::size_t navigable_cells = 0;  // over every scene and storey: 0 means nothing to walk on
    std::array<int, 6> remaining;
    remaining.fill(per_category);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t h = 0; h < specs.size(); ++h) {
      const auto th = std::chrono::steady_clock::now();
      const std::string& spec = specs[h];
      const auto rays = std::make_shared<const fn::sim::RayScene>(fn::sim::load_scene(spec));
      const fn::sim::FloorGrids grids(rays, grid_cfg);
      const std::vector<float> storeys = chosen_storeys(grids.levels(), floor_arg, spec);
      const double load_s = seconds_since(th);  // the scene and its storey search
      const int houses_left = static_cast<int>(specs.size() - h);
      std::array<int, 6> quota;
      for (int c = 0; c < 6; ++c)
        quota[static_cast<std::size_t>(c)] = (remaining[static_cast<std::size_t>(c)] + houses_left - 1) / houses_left;
      for (std::size_t f = 0; f < storeys.size(); ++f) {
        const auto tg = std::chrono::steady_clock::now();
        const fn::sim::NavGrid& grid = grids.at(storeys[f]);
        navigable_cells += grid.navigable_cell_count();
        if (own_scenes)  // a scene from elsewhere: say what looks wrong before episodes are made on it
          for (const std::string& w : fn::sim::check_scene(*rays, grid).warnings)
            std::fprintf(stderr, "gen-episodes: warning: %s: %s\n", spec.c_str(), w.c_str());
        const double grid_s = (f == 0 ? load_s : 0.0) + seconds_since(tg);  // printed as load+grid
        // The scene's quota, shared over its storeys; what one cannot give goes to the next.
        const int storeys_left = static_cast<int>(storeys.size() - f);
        std::array<int, 6> share;
        for (int c = 0; c < 6; ++c)
          share[static_cast<std::size_t>(c)] = (quota[static_cast<std::size_t>(c)] + storeys_left - 1) / storeys_left;
        fn::sim::EpisodeGenerator gen(grid, protocol, stored_scene_id(spec, out),
                                      static_cast<std::uint64_t>(seed) * 1000003ULL + h + 7919ULL * f);
        const auto episodes = gen.generate(share, static_cast<std::size_t>(max_paths));
        for (const auto& e : episodes) by_cat[static_cast<std::size_t>(e.category->index())].push_back(e);
        const auto& st = gen.stats();
        for (int c = 0; c < 6; ++c) {
          remaining[static_cast<std::size_t>(c)] -= static_cast<int>(st.per_category[static_cast<std::size_t>(c)]);
          quota[static_cast<std::size_t>(c)] -= static_cast<int>(st.per_category[static_cast<std::size_t>(c)]);
        }
        std::string where = spec;
        if (grid.config().floor_level) {
          char storey[48];
          std::snprintf(storey, sizeof storey, " (storey at %.2f m)", *grid.config().floor_level);
          where += storey;
        }
        std::fprintf(stderr, "[%zu/%zu] %s: %zu navigable cells, %d island%s, load+grid %.2f s; %zu episodes (", h + 1,
                     specs.size(), where.c_str(), grid.navigable_cell_count(), grid.island_count(),
                     grid.island_count() == 1 ? "" : "s", grid_s,
                     episodes.size());
        for (int c = 0; c < 6; ++c) std::fprintf(stderr, "%s%zu", c ? " " : "", st.per_category[static_cast<std::size_t>(c)]);
        std::fprintf(stderr, "), %zu paths tried, %zu followed, %zu dropped (>= %d actions); %.1f s (total %.1f s)\n",
                     st.paths_tried, st.paths_followed, st.paths_dropped_long, protocol.max_follower_actions,
                     seconds_since(th), seconds_since(t0));
      }
    }
    if (wanted < per_category) {
      // Evenly thinned, each category offset by its index: the 6 x wanted picks lie at distinct places of
      // the per-house ordered lists, so together they reach every house; their order is the large set's.
      for (int c = 0; c < 6; ++c) {
        auto& v = by_cat[static_cast<std::size_t>(c)];
        std::vector<fn::sim::Episode> kept;
        for (int k = 0; k < wanted && !v.empty(); ++k) {
          const std::size_t at = std::size_t((6LL * k + c) * static_cast<long long>(v.size()) / (6LL * wanted));
          kept.push_back(v[std::min(at, v.size() - 1)]);
        }
        v = std::move(kept);
      }
      std::fprintf(stderr, "thinned the %d-per-category set to %d per category, spread over its houses\n", per_category,
                   wanted);
    }
    // Nothing made is an error, not a set of empty files that a bench would run as "0 episodes".
    std::size_t made = 0;
    for (const auto& v : by_cat) made += v.size();
    if (made == 0) {
      std::string scenes;
      for (const auto& spec : specs) scenes += (scenes.empty() ? "" : ", ") + spec;
      throw std::runtime_error(
          "no episode could be made from " + scenes + ": " +
          (navigable_cells == 0 ? std::string("no cell is navigable (is the floor there, in metres, with +Y up? "
                                              "`feudalnav topdown SCENE` shows what the grid sees)")
                                : std::to_string(navigable_cells) + " navigable cells, but no start and goal at the " +
                                      protocol_name + " protocol's distances (a larger scene, or --protocol)") +
          "; nothing was written");
    }
    for (const auto& c : fn::sim::all_categories())
      if (const auto n = by_cat[static_cast<std::size_t>(c.index())].size(); int(n) < wanted)
        std::fprintf(stderr, "gen-episodes: warning: %s has %zu of the %d episodes asked for: the scenes hold no more\n",
                     c.name().c_str(), n, wanted);
    std::filesystem::create_directories(out);
    std::cout << "category        episodes  file\n";
    std::size_t total = 0;
    for (const auto& c : fn::sim::all_categories()) {
      auto& v = by_cat[static_cast<std::size_t>(c.index())];
      for (std::size_t k = 0; k < v.size(); ++k) v[k].episode_id = std::to_string(k);
      const std::string path = fn::sim::category_episode_file(out.string(), c);
      fn::sim::write_episodes(path, v);
      total += v.size();
      std::printf("%-15s %8zu  %s\n", c.name().c_str(), v.size(), path.c_str());
    }
    std::printf("total           %8zu  (%s protocol, %zu houses, %.1f s)\n", total, protocol_name.c_str(),
                specs.size(), seconds_since(t0));
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("gen-episodes", "generate NRNS-protocol image-goal test episodes (JSON.gz)", run_gen_episodes);
