#include "cli/export_command.hpp"

#include <iostream>

#include "cli/cli_io.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

namespace laneplan::cli {

CLI::App* add_export_command(CLI::App& app, ExportArgs& args) {
  CLI::App* exp = app.add_subcommand("export", "Write a laneplan map in another format.");
  exp->require_subcommand(1);
  CLI::App* nav2 = exp->add_subcommand("nav2", "The lane network as a Nav2 route graph (GeoJSON)");
  nav2->add_option("map", args.map, "Map manifest (YAML)")->required();
  nav2->add_option("-o,--output", args.output, "GeoJSON file (default: stdout)");
  nav2->footer(kExitCodesFooter);
  return nav2;
}

int run_export_nav2(const ExportArgs& args) {
  const auto map = Map::build(io::load_map(args.map));
  write_output(args.output, import::export_nav2(*map));
  if (!args.output.empty()) std::cerr << "laneplan: wrote " << args.output << "\n";
  return kExitOk;
}

}  // namespace laneplan::cli
