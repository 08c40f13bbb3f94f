#include "cli/info_command.hpp"

#include <sys/resource.h>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/cli_io.hpp"

namespace laneplan::cli {
namespace {

double peak_memory_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

nlohmann::ordered_json info_json(const std::string& path, const LoadedMap& loaded,
                                 double memory_mb) {
  const MapStats& s = loaded.map->stats();
  const Bounds2 b = s.bounds;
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
  const MapStats& s = loaded.map->stats();
  const Bounds2 b = s.bounds;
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

}  // namespace

CLI::App* add_info_command(CLI::App& app, InfoArgs& args) {
  CLI::App* cmd = app.add_subcommand("info", "Counts, bounds, build time and memory of a map.");
  cmd->add_option("map", args.map, "Map manifest (YAML)")->required();
  cmd->add_flag("--json", args.json, "Print a JSON object");
  cmd->footer(kExitCodesFooter);
  return cmd;
}

int run_info_command(const InfoArgs& args) {
  const LoadedMap loaded = load_map_file(args.map);
  const double memory_mb = peak_memory_mb();
  write_output("", args.json ? info_json(args.map, loaded, memory_mb).dump(2) + "\n"
                             : info_text(args.map, loaded, memory_mb));
  return kExitOk;
}

}  // namespace laneplan::cli
