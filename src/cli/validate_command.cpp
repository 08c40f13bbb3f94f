#include "cli/validate_command.hpp"

#include <iostream>

#include "cli/cli_io.hpp"
#include "laneplan/validate.hpp"

namespace laneplan::cli {

CLI::App* add_validate_command(CLI::App& app, std::string& map) {
  CLI::App* cmd =
      app.add_subcommand("validate", "List every error and warning of a map, one per line.");
  cmd->add_option("map", map, "Map manifest (YAML)")->required();
  cmd->footer(kExitCodesFooter);
  return cmd;
}

int run_validate_command(const std::string& path) {
  check_readable(path);
  const io::Diagnostics diagnostics = validate_map(path);
  std::size_t errors = 0, warnings = 0;
  for (const io::Diagnostic& d : diagnostics) {
    std::cout << d.format() << "\n";
    (d.severity == io::Severity::kError ? errors : warnings) += 1;
  }
  std::cout << std::flush;
  std::cerr << errors << (errors == 1 ? " error, " : " errors, ") << warnings
            << (warnings == 1 ? " warning\n" : " warnings\n");
  return errors == 0 ? kExitOk : kExitBad;
}

}  // namespace laneplan::cli
