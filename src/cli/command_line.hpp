// The command line of `laneplan`: its subcommands (one file each, cli/*_command),
// parsed into plain argument structs, the checks of every value that needs no
// file, and the dispatch to the chosen command. fuzz/fuzz_cli_args.cpp drives
// the parsing and the checks.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/batch_command.hpp"
#include "cli/cover_command.hpp"
#include "cli/export_command.hpp"
#include "cli/import_command.hpp"
#include "cli/info_command.hpp"
#include "cli/plan_command.hpp"
#include "cli/render_command.hpp"

namespace laneplan::cli {

enum class Command {
  kNone,
  kPlan,
  kValidate,
  kInfo,
  kRender,
  kBatch,
  kImportNav2,
  kImportLanelet2,
  kExportNav2,
  kCover
};

struct CommandLine {
  Command command = Command::kNone;
  /// Set when parsing alone ends the run: 0 after --help or --version, 2 for a
  /// syntax error (already reported on err).
  std::optional<int> exit_code;
  PlanArgs plan;
  std::string validate_map;
  InfoArgs info;
  RenderArgs render;
  ImportArgs import;
  ExportArgs export_nav2;
  BatchArgs batch;
  CoverArgs cover;
};

/// Parses argv (argv[0] is the program). Help and version go to out, syntax
/// errors to err as "laneplan: ...". Never throws for any argv.
CommandLine parse_command_line(int argc, const char* const* argv, std::ostream& out,
                               std::ostream& err);

/// Converts every value of line that needs no file, as running the command
/// would; throws UsageError naming the first bad one.
void check_arguments(const CommandLine& line);

/// Runs the command parsing chose (line.exit_code unset): its exit code. Bad
/// maps, arguments and files throw (laneplan::Error), which main() reports.
int run_command(const CommandLine& line);

}  // namespace laneplan::cli
