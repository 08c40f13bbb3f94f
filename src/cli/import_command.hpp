// `laneplan import nav2 GRAPH.geojson [--occupancy MAP.yaml] [--corridor W]
// [--junction-radius R] [--param KEY=VALUE]... -o OUT.yaml` and `laneplan import
// lanelet2 MAP.osm --origin LAT,LON [--projector local_cartesian|utm]
// [--participant P] [--param KEY=VALUE]... -o OUT.yaml` (docs/nav2.md, docs/lanelet2.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "laneplan/import.hpp"

namespace laneplan::cli {

struct ImportArgs {
  std::string input;
  std::string output;  ///< the manifest to write, OUT.yaml
  std::vector<std::string> params;
  // nav2
  std::string occupancy;
  double corridor = 2.0;
  double junction_radius = 0.0;
  // lanelet2
  std::string origin;
  std::string projector = "local_cartesian";
  std::string participant = "vehicle";
};

/// The subcommands' handles, to see which one was chosen.
struct ImportCommands {
  CLI::App* import_nav2 = nullptr;
  CLI::App* import_lanelet2 = nullptr;
};

/// Registers `import` with its two subcommands.
ImportCommands add_import_command(CLI::App& app, ImportArgs& args);

/// The importers' options from the arguments; a bad --param or --origin is a
/// UsageError.
laneplan::import::Nav2Options nav2_options(const ImportArgs& args);
laneplan::import::Lanelet2Options lanelet2_options(const ImportArgs& args);

/// OUT.yaml -> its folder and stem, for write_map; another extension is a
/// UsageError.
std::pair<std::string, std::string> split_output(const std::string& output);

/// Runs the chosen one: 0 done, 2 with every problem printed and nothing written.
int run_import_nav2(const ImportArgs& args);
int run_import_lanelet2(const ImportArgs& args);

}  // namespace laneplan::cli
