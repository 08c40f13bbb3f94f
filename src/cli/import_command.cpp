#include "cli/import_command.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/cli_io.hpp"
#include "laneplan/error.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

namespace laneplan::cli {
namespace {

using Clock = std::chrono::steady_clock;

laneplan::import::ParameterList parse_params(const std::vector<std::string>& params) {
  import::ParameterList out;
  for (const std::string& p : params) {
    const std::size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("--param \"" + p + "\": expected KEY=VALUE (e.g. robot_radius=0.3)");
    }
    out.emplace_back(p.substr(0, eq), p.substr(eq + 1));
  }
  return out;
}

bool parse_degrees(const std::string& token, double& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  return first != last && ec == std::errc() && end == last && std::isfinite(value);
}

// "LAT,LON" in degrees.
void parse_origin(const std::string& text, import::Lanelet2Options& options) {
  const std::size_t comma = text.find(',');
  double lat = 0.0, lon = 0.0;
  if (comma == std::string::npos || !parse_degrees(text.substr(0, comma), lat) ||
      !parse_degrees(text.substr(comma + 1), lon)) {
    throw UsageError("--origin \"" + text +
                     "\": expected LAT,LON in degrees (e.g. 49,8.4 for the Lanelet2 example)");
  }
  options.origin_lat = lat;
  options.origin_lon = lon;
}

// Prints every diagnostic; true when there is no error.
bool report(const io::Diagnostics& diagnostics) {
  std::size_t errors = 0;
  for (const io::Diagnostic& d : diagnostics) {
    std::cerr << d.format() << "\n";
    errors += d.severity == io::Severity::kError ? 1 : 0;
  }
  if (errors > 0) {
    std::cerr << "laneplan: " << errors << (errors == 1 ? " error" : " errors")
              << "; nothing written\n";
  }
  return errors == 0;
}

void summary(const MapData& data, const std::string& output, Clock::time_point t0) {
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::cerr << "laneplan: wrote " << output << ": " << data.lanes.size() << " lanes, "
            << data.areas.size() << " areas (" << ms << " ms)\n";
}

}  // namespace

ImportCommands add_import_command(CLI::App& app, ImportArgs& a) {
  ImportCommands c;
  CLI::App* import = app.add_subcommand("import", "Make a laneplan map from another format.");
  import->require_subcommand(1);
  c.import_nav2 = import->add_subcommand("nav2", "A Nav2 route graph (GeoJSON) -> OUT.yaml");
  c.import_nav2->add_option("graph", a.input, "Route graph (GeoJSON)")->required();
  c.import_nav2->add_option("--occupancy", a.occupancy,
                            "map_server YAML: copied beside OUT.yaml; its free cells are free");
  c.import_nav2->add_option("--corridor", a.corridor,
                            "Width of the passage around each edge, m (default 2)");
  c.import_nav2->add_option("--junction-radius", a.junction_radius,
                            "Radius of the intersection at a junction node, m (default: "
                            "the corridor width)");
  c.import_lanelet2 = import->add_subcommand("lanelet2", "A Lanelet2 map (OSM XML) -> OUT.yaml");
  c.import_lanelet2->add_option("map", a.input, "Lanelet2 map (.osm)")->required();
  c.import_lanelet2->add_option("--origin", a.origin, "Map origin LAT,LON, degrees")->required();
  c.import_lanelet2->add_option("--projector", a.projector, "local_cartesian (default) or utm")
      ->check(CLI::IsMember({"local_cartesian", "utm"}));
  c.import_lanelet2->add_option("--participant", a.participant,
                                "Road user whose lanelets become lanes (default vehicle)");
  for (CLI::App* cmd : {c.import_nav2, c.import_lanelet2}) {
    cmd->add_option("--param", a.params, "Map parameter KEY=VALUE for the manifest (repeatable)");
    cmd->add_option("-o,--output", a.output, "Manifest to write (OUT.yaml, + OUT.geojson)")
        ->required();
    cmd->footer(kExitCodesFooter);
  }
  return c;
}

std::pair<std::string, std::string> split_output(const std::string& output) {
  const std::filesystem::path path(output);
  const std::string ext = path.extension().string();
  if (ext != ".yaml" && ext != ".yml") {
    throw UsageError("-o \"" + output + "\": the output is a map manifest, OUT.yaml");
  }
  return {path.parent_path().string(), path.stem().string()};
}

laneplan::import::Nav2Options nav2_options(const ImportArgs& args) {
  import::Nav2Options options;
  options.corridor_width = args.corridor;
  options.junction_radius = args.junction_radius;
  options.occupancy = args.occupancy;
  options.parameters = parse_params(args.params);
  return options;
}

laneplan::import::Lanelet2Options lanelet2_options(const ImportArgs& args) {
  import::Lanelet2Options options;
  parse_origin(args.origin, options);
  options.projector =
      args.projector == "utm" ? import::Projector::kUtm : import::Projector::kLocalCartesian;
  options.participant = args.participant;
  options.parameters = parse_params(args.params);
  return options;
}

int run_import_nav2(const ImportArgs& args) {
  const auto t0 = Clock::now();
  const import::Nav2Options options = nav2_options(args);
  const auto [dir, stem] = split_output(args.output);
  MapData data;
  if (!report(import::import_nav2(args.input, options, data))) return kExitBad;
  if (options.occupancy.empty()) {
    io::write_map(data, dir, stem);
  } else {
    io::write_map_copying_occupancy(data, dir, stem, options.occupancy);
  }
  summary(data, args.output, t0);
  return kExitOk;
}

int run_import_lanelet2(const ImportArgs& args) {
  const auto t0 = Clock::now();
  const import::Lanelet2Options options = lanelet2_options(args);
  const auto [dir, stem] = split_output(args.output);
  MapData data;
  if (!report(import::import_lanelet2(args.input, options, data))) return kExitBad;
  io::write_map(data, dir, stem);
  summary(data, args.output, t0);
  return kExitOk;
}

}  // namespace laneplan::cli
