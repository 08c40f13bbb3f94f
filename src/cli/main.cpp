// laneplan: the command-line tool.
//
//   laneplan plan MAP.yaml --start X,Y[,THETA] --goal X,Y[,THETA]
//                [--format json|geojson|csv] [-o FILE] [--svg FILE] [--png FILE] [--png-scale
//                PX_PER_M] [--repeat N]
//                [--intersection-mode exact|piecewise] [--reverse-mapping paper|projection]
//                [--cut-radius R] [--no-line-of-sight] [--no-fallback] [--via X,Y[,THETA]]...
//                [--close LANE_ID]...
//                [--block "X1,Y1 X2,Y2 X3,Y3 ..."]... [--smooth]
//   laneplan batch MAP.yaml --queries Q.jsonl [--threads N] [-o R.jsonl]
//   laneplan validate MAP.yaml
//   laneplan info MAP.yaml [--json]
//   laneplan import nav2 GRAPH.geojson [--occupancy MAP.yaml] [--corridor W]
//                  [--junction-radius R] [--param KEY=VALUE]... -o OUT.yaml
//   laneplan import lanelet2 MAP.osm --origin LAT,LON [--projector local_cartesian|utm]
//                  [--participant vehicle] [--param KEY=VALUE]... -o OUT.yaml
//   laneplan export nav2 MAP.yaml [-o GRAPH.geojson]
//   laneplan cover MAP.yaml --lanes [all] | --areas ID[,ID]... [--width W]
//                  [--angle DEG|auto] [--start X,Y] [-o FILE.json] [--svg FILE.svg]
//   laneplan render MAP.yaml --layer static|semantic|combined --intersection ID
//                  -o FILE.png|.pgm|.svg [--scale PX_PER_M]
//
// Exit codes (a contract scripts rely on): 0 path found / map valid / picture
// written / tour or mission planned, 1 no path, 2 bad map, bad arguments (an unknown intersection
// id too) or a file that cannot be read or written. Every failure is reported on stderr as
// "laneplan: ..." naming the file; nothing escapes main as an exception.
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/arguments.hpp"
#include "cli/command_line.hpp"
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

/// A bad argument or an unusable file: exit 2 with the message.
class CliError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Clock = std::chrono::steady_clock;
using laneplan::cli::Command;
using laneplan::cli::CommandLine;
using laneplan::cli::PlanArgs;
using laneplan::cli::RenderArgs;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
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

int run_plan(const PlanArgs& args) {
  const laneplan::PlanRequest request = laneplan::cli::request_of(args);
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
  if (!args.svg.empty()) write_output(args.svg, laneplan::render_svg(*loaded.map, result, request));
  if (!args.png.empty()) {
    laneplan::PngOptions png;
    png.scale = args.png_scale;
    if (!args.png_region.empty()) png.region = laneplan::cli::parse_region(args.png_region);
    write_output(args.png, laneplan::render_png(*loaded.map, result, request, png));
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

laneplan::PotentialLayer parse_layer(const std::string& name) {
  if (name == "static") return laneplan::PotentialLayer::kStatic;
  if (name == "semantic") return laneplan::PotentialLayer::kSemantic;
  return laneplan::PotentialLayer::kCombined;  // CLI11 has checked the name
}

int run_render(const RenderArgs& args) {
  const std::string format = laneplan::cli::image_format(args.output);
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

int run(int argc, char** argv) {
  const CommandLine line = laneplan::cli::parse_command_line(argc, argv, std::cout, std::cerr);
  if (line.exit_code) return *line.exit_code;
  switch (line.command) {
    case Command::kPlan:
      return run_plan(line.plan);
    case Command::kValidate:
      return run_validate(line.validate_map);
    case Command::kInfo:
      return run_info(line.info_map, line.info_json);
    case Command::kRender:
      return run_render(line.render);
    case Command::kBatch:
      return laneplan::cli::run_batch_command(line.batch);
    case Command::kImportNav2:
      return laneplan::cli::run_import_nav2(line.import);
    case Command::kImportLanelet2:
      return laneplan::cli::run_import_lanelet2(line.import);
    case Command::kExportNav2:
      return laneplan::cli::run_export_nav2(line.export_nav2);
    case Command::kCover:
      return laneplan::cli::run_cover_command(line.cover);
    case Command::kNone:
      break;
  }
  return kExitBad;  // parse_command_line sets exit_code when no command was given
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
