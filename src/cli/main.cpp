// laneplan: the command-line tool.
//
//   laneplan plan MAP.yaml --start X,Y[,THETA] --goal X,Y[,THETA]
//                [--format json|geojson|csv] [-o FILE] [--svg FILE] [--png FILE] [--png-scale
//                PX_PER_M] [--repeat N]
//                [--intersection-mode exact|piecewise] [--reverse-mapping paper|projection]
//                [--cut-radius R] [--no-fallback] [--via X,Y[,THETA]]... [--close LANE_ID]...
//                [--block "X1,Y1 X2,Y2 X3,Y3 ..."]... [--smooth]
//   laneplan batch MAP.yaml --queries Q.jsonl [--threads N] [-o R.jsonl]
//   laneplan validate MAP.yaml
//   laneplan info MAP.yaml [--json]
//   laneplan import nav2 GRAPH.geojson [--occupancy MAP.yaml] [--corridor W]
//                  [--junction-radius R] [--param KEY=VALUE]... -o OUT.yaml
//   laneplan import lanelet2 MAP.osm --origin LAT,LON [--projector local_cartesian|utm]
//                  [--participant vehicle] [--param KEY=VALUE]... -o OUT.yaml
//   laneplan export nav2 MAP.yaml [-o GRAPH.geojson]
//   laneplan render MAP.yaml --layer static|semantic|combined --intersection ID
//                  -o FILE.png|.pgm|.svg [--scale PX_PER_M]
//
// Exit codes (a contract scripts rely on): 0 path found / map valid / picture
// written, 1 no path, 2 bad map, bad arguments (an unknown intersection id too)
// or a file that cannot be read or written. Every failure is reported on stderr
// as "laneplan: ..." naming the file; nothing escapes main as an exception.
#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/batch_command.hpp"
#include "cli/import_commands.hpp"
#include "cli/planner_flags.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/output.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/validate.hpp"
#include "laneplan/version.hpp"
#include "output/json.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitNoPath = 1;
constexpr int kExitBad = 2;

// More runs than this is a typo, not a benchmark: even at 1 ms a query it would
// take minutes.
constexpr int kMaxRepeat = 100000;

/// A bad argument or an unusable file: exit 2 with the message.
class CliError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// --- arguments -------------------------------------------------------------------------

/// One decimal number, blanks around it allowed; no hex, no "inf" or "nan"
/// (from_chars with the general format reads neither hex nor a leading '+').
bool parse_number(std::string token, double& value) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!token.empty() && blank(token.back())) token.pop_back();
  std::size_t begin = 0;
  while (begin < token.size() && blank(token[begin])) ++begin;
  if (begin < token.size() && token[begin] == '+') ++begin;
  const char* first = token.data() + begin;
  const char* last = token.data() + token.size();
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  return first != last && ec == std::errc() && end == last && std::isfinite(value);
}

/// Parses "X,Y" or "X,Y,THETA" (finite numbers, nothing else).
laneplan::Pose2 parse_pose(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string token;
  bool ok = !text.empty() && text.back() != ',';
  while (ok && std::getline(in, token, ',')) {
    double v = 0.0;
    ok = parse_number(token, v);
    values.push_back(v);
  }
  if (!ok || values.size() < 2 || values.size() > 3) {
    throw CliError(option + " \"" + text +
                   "\": expected X,Y or X,Y,THETA (2 or 3 finite numbers separated by commas)");
  }
  return {values[0], values[1], values.size() == 3 ? values[2] : 0.0};
}

/// Parses a blocked polygon "X1,Y1 X2,Y2 X3,Y3 ..." (3 or more points).
laneplan::Ring parse_polygon(const std::string& text) {
  std::stringstream in(text);
  std::string token;
  laneplan::Ring ring;
  while (in >> token) {
    const laneplan::Pose2 p = parse_pose("--block point " + std::to_string(ring.size()), token);
    if (std::count(token.begin(), token.end(), ',') != 1)
      throw CliError("--block point " + std::to_string(ring.size()) + " \"" + token +
                     "\": expected X,Y");
    ring.push_back({p.x, p.y});
  }
  if (ring.size() < 3)
    throw CliError("--block \"" + text + "\": expected 3 or more points \"X1,Y1 X2,Y2 X3,Y3 ...\"");
  return ring;
}

/// Parses "MIN_X,MIN_Y,MAX_X,MAX_Y" (finite numbers, max above min).
laneplan::Bounds2 parse_region(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string token;
  bool ok = !text.empty() && text.back() != ',';
  while (ok && std::getline(in, token, ',')) {
    double x = 0.0;
    ok = parse_number(token, x);
    v.push_back(x);
  }
  if (!ok || v.size() != 4 || !(v[2] > v[0] && v[3] > v[1])) {
    throw CliError("--png-region \"" + text +
                   "\": expected MIN_X,MIN_Y,MAX_X,MAX_Y with MAX above MIN (metres)");
  }
  return {v[0], v[1], v[2], v[3]};
}

// --- files -----------------------------------------------------------------------------

/// Fails early, with the file named, for a path that cannot be read: the
/// loaders would say so too, but this gives one message for every subcommand.
void check_readable(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw CliError("cannot read " + path + ": it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CliError("cannot read " + path + ": " + std::strerror(errno));
}

/// Writes text to path, or to stdout when path is empty.
void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw CliError("cannot write " + path + ": " + std::strerror(errno));
  out << text;
  out.flush();
  if (!out) throw CliError("cannot write " + path + ": " + std::strerror(errno));
}

struct LoadedMap {
  std::shared_ptr<const laneplan::Map> map;
  double build_ms = 0.0;  ///< Map::build alone, files excluded
};

LoadedMap load(const std::string& path) {
  check_readable(path);
  laneplan::MapData data = laneplan::io::load_map(path);
  const auto t0 = Clock::now();
  LoadedMap loaded;
  loaded.map = laneplan::Map::build(std::move(data));
  loaded.build_ms = ms_since(t0);
  return loaded;
}

double peak_memory_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

// --- plan ------------------------------------------------------------------------------

struct PlanArgs {
  std::string map;
  std::string start, goal;
  std::string format = "json";
  std::string output;
  std::string svg;
  std::string png;
  double png_scale = 4.0;
  std::string png_region;
  int repeat = 1;
  laneplan::cli::PlannerFlags planner;
  std::vector<std::string> via;
  std::vector<std::string> close;
  std::vector<std::string> block;
};

laneplan::detail::RunTimes summarise(std::vector<double> us) {
  laneplan::detail::RunTimes t;
  t.runs = static_cast<int>(us.size());
  if (us.empty()) return t;
  std::sort(us.begin(), us.end());
  const std::size_t n = us.size();
  t.min = us.front();
  t.max = us.back();
  t.median = n % 2 == 1 ? us[n / 2] : 0.5 * (us[n / 2 - 1] + us[n / 2]);
  return t;
}

std::string format_result(const std::string& format, const laneplan::Map& map,
                          const laneplan::PlanResult& result,
                          const laneplan::detail::RunTimes& times) {
  if (format == "csv") return laneplan::plan_to_csv(map, result);
  const laneplan::PathMetrics metrics = laneplan::compute_metrics(map, result.path);
  if (format == "geojson") return laneplan::plan_to_geojson(map, result, metrics);
  return laneplan::detail::plan_to_json(map, result, metrics, times);
}

laneplan::PlanRequest request_of(const PlanArgs& args) {
  laneplan::PlanRequest request;
  request.start = parse_pose("--start", args.start);
  request.goal = parse_pose("--goal", args.goal);
  for (std::size_t k = 0; k < args.via.size(); ++k)
    request.via.push_back(parse_pose("--via " + std::to_string(k), args.via[k]));
  request.closed_lanes = args.close;
  for (const std::string& b : args.block) request.blocked.push_back(parse_polygon(b));
  laneplan::validate_blocked(request.blocked);
  return request;
}

int run_plan(const PlanArgs& args) {
  const laneplan::PlanRequest request = request_of(args);
  const LoadedMap loaded = load(args.map);
  const laneplan::PlannerOptions options = laneplan::cli::planner_options(args.planner);
  const laneplan::Planner planner(loaded.map, options);

  // Only plan() is timed: loading and building the map are excluded, and so is
  // freeing the previous run's result.
  std::vector<double> us;
  us.reserve(args.repeat);
  laneplan::PlanResult result;
  for (int i = 0; i < args.repeat; ++i) {
    const auto t0 = Clock::now();
    laneplan::PlanResult run = planner.plan(request);
    us.push_back(1000.0 * ms_since(t0));
    result = std::move(run);
  }
  const laneplan::detail::RunTimes times = summarise(std::move(us));

  write_output(args.output, format_result(args.format, *loaded.map, result, times));
  if (!args.svg.empty()) write_output(args.svg, laneplan::render_svg(*loaded.map, &result));
  if (!args.png.empty()) {
    laneplan::PngOptions png;
    png.scale = args.png_scale;
    if (!args.png_region.empty()) png.region = parse_region(args.png_region);
    write_output(args.png, laneplan::render_png(*loaded.map, &result, png));
  }
  if (result.ok()) return kExitOk;
  std::cerr << "laneplan: no path: " << laneplan::to_string(result.status)
            << (result.message.empty() ? "" : ": " + result.message) << "\n";
  return kExitNoPath;
}

// --- validate --------------------------------------------------------------------------

int run_validate(const std::string& path) {
  check_readable(path);
  const laneplan::io::Diagnostics diagnostics = laneplan::validate_map(path);
  std::size_t errors = 0, warnings = 0;
  for (const laneplan::io::Diagnostic& d : diagnostics) {
    std::cout << d.format() << "\n";
    (d.severity == laneplan::io::Severity::kError ? errors : warnings) += 1;
  }
  std::cout << std::flush;
  std::cerr << errors << (errors == 1 ? " error, " : " errors, ") << warnings
            << (warnings == 1 ? " warning\n" : " warnings\n");
  return errors == 0 ? kExitOk : kExitBad;
}

// --- info ------------------------------------------------------------------------------

nlohmann::ordered_json info_json(const std::string& path, const LoadedMap& loaded,
                                 double memory_mb) {
  const laneplan::MapStats& s = loaded.map->stats();
  const laneplan::Bounds2 b = s.bounds;
  nlohmann::ordered_json j;
  j["map"] = path;
  j["name"] = loaded.map->data().name;
  j["areas"] = {{"total", s.passages + s.intersections + s.parkings + s.obstacles},
                {"passage", s.passages},
                {"intersection", s.intersections},
                {"parking", s.parkings},
                {"obstacle", s.obstacles}};
  j["lane_features"] = s.lane_features;
  j["lanes"] = s.lanes;
  j["connections"] = s.connections;
  j["reverse_pairs"] = s.reverse_pairs;
  j["closed_lanes"] = s.closed_lanes;
  j["blocked_lanes"] = s.blocked_lanes;
  j["build_ms"] = loaded.build_ms;
  if (b.empty()) {
    j["bounds"] = nullptr;
  } else {
    j["bounds"] = {{"min_x", b.min_x}, {"min_y", b.min_y}, {"max_x", b.max_x}, {"max_y", b.max_y}};
  }
  j["grid"] = {
      {"width", s.grid_width}, {"height", s.grid_height}, {"resolution", s.grid_resolution}};
  j["potential_maps"] = {{"count", s.potential_maps},
                         {"cells", s.potential_cells},
                         {"build_ms", s.potential_build_ms}};
  j["boundary_crossings"] = s.boundary_crossings;
  j["peak_memory_mb"] = memory_mb;
  return j;
}

std::string info_text(const std::string& path, const LoadedMap& loaded, double memory_mb) {
  const laneplan::MapStats& s = loaded.map->stats();
  const laneplan::Bounds2 b = s.bounds;
  char buf[512];
  std::string out;
  auto line = [&](const char* fmt, auto... values) {
    std::snprintf(buf, sizeof buf, fmt, values...);
    out += buf;
  };
  line("map:             %s (%s)\n", loaded.map->data().name.c_str(), path.c_str());
  line("areas:           %zu (passage %zu, intersection %zu, parking %zu, obstacle %zu)\n",
       s.passages + s.intersections + s.parkings + s.obstacles, s.passages, s.intersections,
       s.parkings, s.obstacles);
  line("lane features:   %zu\n", s.lane_features);
  line("lanes:           %zu (two-node)\n", s.lanes);
  line("connections:     %zu\n", s.connections);
  line("reverse pairs:   %zu\n", s.reverse_pairs);
  line("closed lanes:    %zu\n", s.closed_lanes);
  line("blocked lanes:   %zu\n", s.blocked_lanes);
  line("build time:      %.1f ms\n", loaded.build_ms);
  if (b.empty()) {
    out += "bounds:          (empty)\n";
  } else {
    line("bounds:          [%g, %g] - [%g, %g] m (%g x %g m)\n", b.min_x, b.min_y, b.max_x, b.max_y,
         b.max_x - b.min_x, b.max_y - b.min_y);
  }
  line("static layer:    %d x %d cells at %g m\n", s.grid_width, s.grid_height, s.grid_resolution);
  line("potential maps:  %zu (%zu cells, built in %.1f ms)\n", s.potential_maps, s.potential_cells,
       s.potential_build_ms);
  line("boundary points: %zu (lanes entering or leaving intersections)\n", s.boundary_crossings);
  line("peak memory:     %.1f MB\n", memory_mb);
  return out;
}

int run_info(const std::string& path, bool json) {
  const LoadedMap loaded = load(path);
  const double memory_mb = peak_memory_mb();
  write_output("", json ? info_json(path, loaded, memory_mb).dump(2) + "\n"
                        : info_text(path, loaded, memory_mb));
  return kExitOk;
}

// --- render ----------------------------------------------------------------------------

struct RenderArgs {
  std::string map;
  std::string layer = "combined";
  std::string intersection;
  std::string output;
  double scale = 50.0;  ///< SVG pixels per metre: an intersection is only ~10 m wide
};

laneplan::PotentialLayer parse_layer(const std::string& name) {
  if (name == "static") return laneplan::PotentialLayer::kStatic;
  if (name == "semantic") return laneplan::PotentialLayer::kSemantic;
  return laneplan::PotentialLayer::kCombined;  // CLI11 has checked the name
}

/// ".png", ".pgm" or ".svg" (any case), else a CliError: checked before the map
/// is built, so a typo costs no build time.
std::string image_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".pgm" && ext != ".svg") {
    throw CliError("-o " + path + ": unknown picture format \"" + ext +
                   "\" (the file name must end in .png, .pgm or .svg)");
  }
  return ext;
}

int run_render(const RenderArgs& args) {
  const std::string format = image_format(args.output);
  const laneplan::PotentialLayer layer = parse_layer(args.layer);
  const LoadedMap loaded = load(args.map);
  const laneplan::PotentialMap* potential = loaded.map->potential_map(args.intersection);
  if (potential == nullptr) {
    std::string ids;
    for (const laneplan::PotentialMap& p : loaded.map->potential_maps()) {
      ids += (ids.empty() ? "" : ", ") + p.id;
    }
    throw CliError("unknown intersection \"" + args.intersection + "\" in " + args.map +
                   (ids.empty() ? ": the map has no intersection" : "; valid ids: " + ids));
  }
  std::string picture;
  if (format == ".png") {
    picture = laneplan::render_layer_png(*potential, layer);
  } else if (format == ".pgm") {
    picture = laneplan::render_layer_pgm(*potential, layer);
  } else {
    laneplan::SvgOptions options;
    options.scale = args.scale;
    picture = laneplan::render_layer_svg(*loaded.map, *potential, layer, options);
  }
  write_output(args.output, picture);
  return kExitOk;
}

// --- command line ----------------------------------------------------------------------

constexpr const char* kExitCodes =
    "Exit codes: 0 path found / map valid / picture written, 1 no path, 2 bad map, bad "
    "arguments, unknown intersection or a file that cannot be read or written.";

void add_plan(CLI::App& app, PlanArgs& plan, CLI::App*& cmd) {
  cmd = app.add_subcommand("plan", "Plan a path from --start to --goal on a map.");
  cmd->add_option("map", plan.map, "Map manifest (YAML)")->required();
  cmd->add_option("--start", plan.start, "Start X,Y[,THETA] (metres, radians)")->required();
  cmd->add_option("--goal", plan.goal, "Goal X,Y[,THETA] (metres, radians)")->required();
  cmd->add_option("--format", plan.format, "Output format (default json)")
      ->check(CLI::IsMember({"json", "geojson", "csv"}));
  cmd->add_option("-o,--output", plan.output, "Write the output to FILE instead of stdout");
  cmd->add_option("--svg", plan.svg, "Also draw the map and the path to FILE (SVG)");
  cmd->add_option("--png", plan.png, "Also draw the map and the path to FILE (PNG)");
  cmd->add_option("--png-scale", plan.png_scale, "Pixels per metre of the PNG (default 4)")
      ->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--png-region", plan.png_region,
                  "Draw only MIN_X,MIN_Y,MAX_X,MAX_Y of the map (metres; default: all of it)");
  cmd->add_option("--repeat", plan.repeat, "Plan N times and report the times (default 1)")
      ->check(CLI::Range(1, kMaxRepeat));
  laneplan::cli::add_planner_flags(*cmd, plan.planner);
  cmd->add_option("--via", plan.via,
                  "Pass through X,Y[,THETA] on the way, in the order given (repeatable)");
  cmd->add_option("--close", plan.close,
                  "Do not travel the lane feature with this id in this query (repeatable)");
  cmd->add_option("--block", plan.block,
                  "Keep robot_radius away from the polygon \"X1,Y1 X2,Y2 X3,Y3 ...\" in this "
                  "query (repeatable)");
  cmd->footer(kExitCodes);
}

void add_render(CLI::App& app, RenderArgs& render, CLI::App*& cmd) {
  cmd = app.add_subcommand(
      "render", "Draw a layer of one intersection's potential map (like the paper's Fig. 5).");
  cmd->add_option("map", render.map, "Map manifest (YAML)")->required();
  cmd->add_option("--layer", render.layer, "static, semantic or combined (default combined)")
      ->check(CLI::IsMember({"static", "semantic", "combined"}));
  cmd->add_option("--intersection", render.intersection, "Id of the intersection")->required();
  cmd->add_option("-o,--output", render.output,
                  "Picture file; its extension (.png, .pgm, .svg) chooses the format")
      ->required();
  cmd->add_option("--scale", render.scale, "SVG pixels per metre (default 50)")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->footer(kExitCodes);
}

int run(int argc, char** argv) {
  CLI::App app{"laneplan: global path planning on a unidirectional road network.", "laneplan"};
  app.footer(kExitCodes);
  app.set_version_flag("--version", std::string("laneplan ") + laneplan::kVersion);
  app.require_subcommand(0, 1);

  PlanArgs plan;
  CLI::App* plan_cmd = nullptr;
  add_plan(app, plan, plan_cmd);

  std::string validate_map;
  CLI::App* validate_cmd =
      app.add_subcommand("validate", "List every error and warning of a map, one per line.");
  validate_cmd->add_option("map", validate_map, "Map manifest (YAML)")->required();
  validate_cmd->footer(kExitCodes);

  std::string info_map;
  bool info_as_json = false;
  CLI::App* info_cmd =
      app.add_subcommand("info", "Counts, bounds, build time and memory of a map.");
  info_cmd->add_option("map", info_map, "Map manifest (YAML)")->required();
  info_cmd->add_flag("--json", info_as_json, "Print a JSON object");
  info_cmd->footer(kExitCodes);

  RenderArgs render;
  CLI::App* render_cmd = nullptr;
  add_render(app, render, render_cmd);

  laneplan::cli::ImportArgs import_args;
  laneplan::cli::ExportArgs export_args;
  const laneplan::cli::ImportCommands convert =
      laneplan::cli::add_import_commands(app, import_args, export_args, kExitCodes);
  laneplan::cli::BatchArgs batch_args;
  CLI::App* batch_cmd = laneplan::cli::add_batch_command(app, batch_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "laneplan: " << e.what() << "\nRun with --help for more information.\n";
    return kExitBad;
  }

  if (*plan_cmd) return run_plan(plan);
  if (*validate_cmd) return run_validate(validate_map);
  if (*info_cmd) return run_info(info_map, info_as_json);
  if (*render_cmd) return run_render(render);
  if (*batch_cmd) return laneplan::cli::run_batch_command(batch_args);
  if (*convert.import_nav2) return laneplan::cli::run_import_nav2(import_args);
  if (*convert.import_lanelet2) return laneplan::cli::run_import_lanelet2(import_args);
  if (*convert.export_nav2) return laneplan::cli::run_export_nav2(export_args);
  std::cerr << app.help();
  return kExitBad;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const CliError& e) {
    std::cerr << "laneplan: " << e.what() << "\n";
  } catch (const laneplan::MapError& e) {
    std::cerr << "laneplan: bad map: " << e.what() << "\n";
  } catch (const laneplan::Error& e) {
    std::cerr << "laneplan: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "laneplan: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "laneplan: unknown error\n";
  }
  return kExitBad;
}
