// The command line of `laneplan`: its subcommands, parsed into plain argument
// structs, and the checks of every value that needs no file. Kept apart from
// running the commands so that fuzz/fuzz_cli_args.cpp can drive all of it.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/batch_command.hpp"
#include "cli/cover_command.hpp"
#include "cli/import_commands.hpp"
#include "cli/planner_flags.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::cli {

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
  PlannerFlags planner;
  std::vector<std::string> via;
  std::vector<std::string> close;
  std::vector<std::string> block;
};

struct RenderArgs {
  std::string map;
  std::string layer = "combined";
  std::string intersection;
  std::string output;
  double scale = 50.0;  ///< SVG pixels per metre: an intersection is only ~10 m wide
};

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
  std::string info_map;
  bool info_json = false;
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

/// The request of `plan`: its poses, via-points, closures and polygons.
PlanRequest request_of(const PlanArgs& args);

/// ".png", ".pgm" or ".svg" (lower case) of a picture path, else a UsageError.
std::string image_format(const std::string& path);

/// Converts every value of line that needs no file, as running the command
/// would; throws UsageError naming the first bad one.
void check_arguments(const CommandLine& line);

}  // namespace laneplan::cli
