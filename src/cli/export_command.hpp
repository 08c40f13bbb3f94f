// `laneplan export nav2 MAP [-o GRAPH.geojson]`: the lane network as a Nav2 route
// graph (docs/nav2.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace laneplan::cli {

struct ExportArgs {
  std::string map;
  std::string output;  ///< GRAPH.geojson; empty: stdout
};

/// Registers `export` with its subcommand `nav2`; the handle of `nav2` says whether
/// it was chosen.
CLI::App* add_export_command(CLI::App& app, ExportArgs& args);

/// Writes the graph; 0.
int run_export_nav2(const ExportArgs& args);

}  // namespace laneplan::cli
