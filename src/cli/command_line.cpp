#include "cli/command_line.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "cli/arguments.hpp"
#include "cli/cli_io.hpp"
#include "cli/validate_command.hpp"
#include "laneplan/error.hpp"
#include "laneplan/version.hpp"

namespace laneplan::cli {
namespace {

/// Which subcommand parsing chose: one pointer per Command value but kNone.
struct Subcommands {
  std::vector<std::pair<CLI::App*, Command>> all;
  Command chosen() const {
    for (const auto& [app, command] : all) {
      if (*app) return command;
    }
    return Command::kNone;
  }
};

Subcommands add_subcommands(CLI::App& app, CommandLine& line) {
  Subcommands s;
  s.all.emplace_back(add_plan_command(app, line.plan), Command::kPlan);
  s.all.emplace_back(add_validate_command(app, line.validate_map), Command::kValidate);
  s.all.emplace_back(add_info_command(app, line.info), Command::kInfo);
  s.all.emplace_back(add_render_command(app, line.render), Command::kRender);
  const ImportCommands import = add_import_command(app, line.import);
  s.all.emplace_back(import.import_nav2, Command::kImportNav2);
  s.all.emplace_back(import.import_lanelet2, Command::kImportLanelet2);
  s.all.emplace_back(add_export_command(app, line.export_nav2), Command::kExportNav2);
  s.all.emplace_back(add_batch_command(app, line.batch), Command::kBatch);
  s.all.emplace_back(add_cover_command(app, line.cover), Command::kCover);
  return s;
}

}  // namespace

CommandLine parse_command_line(int argc, const char* const* argv, std::ostream& out,
                               std::ostream& err) {
  CommandLine line;
  CLI::App app{"laneplan: global path planning on a unidirectional road network.", "laneplan"};
  app.footer(kExitCodesFooter);
  app.set_version_flag("--version", std::string("laneplan ") + kVersion);
  app.require_subcommand(0, 1);
  const Subcommands subcommands = add_subcommands(app, line);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    line.exit_code = app.exit(e, out, err);
    return line;
  } catch (const CLI::CallForAllHelp& e) {
    line.exit_code = app.exit(e, out, err);
    return line;
  } catch (const CLI::CallForVersion& e) {
    line.exit_code = app.exit(e, out, err);
    return line;
  } catch (const CLI::ParseError& e) {
    err << "laneplan: " << e.what() << "\nRun with --help for more information.\n";
    line.exit_code = 2;
    return line;
  }
  line.command = subcommands.chosen();
  if (line.command == Command::kNone) {
    err << app.help();
    line.exit_code = 2;
  }
  return line;
}

void check_arguments(const CommandLine& line) {
  switch (line.command) {
    case Command::kPlan:
      check_plan_arguments(line.plan);
      break;
    case Command::kRender:
      image_format(line.render.output);
      break;
    case Command::kBatch:
      validate(planner_options(line.batch.planner));
      break;
    case Command::kCover:
      check_cover_arguments(line.cover);
      break;
    case Command::kImportNav2:
      nav2_options(line.import);
      split_output(line.import.output);
      break;
    case Command::kImportLanelet2:
      lanelet2_options(line.import);
      split_output(line.import.output);
      break;
    case Command::kNone:
    case Command::kValidate:
    case Command::kInfo:
    case Command::kExportNav2:
      break;
  }
}

int run_command(const CommandLine& line) {
  switch (line.command) {
    case Command::kPlan:
      return run_plan_command(line.plan);
    case Command::kValidate:
      return run_validate_command(line.validate_map);
    case Command::kInfo:
      return run_info_command(line.info);
    case Command::kRender:
      return run_render_command(line.render);
    case Command::kBatch:
      return run_batch_command(line.batch);
    case Command::kImportNav2:
      return run_import_nav2(line.import);
    case Command::kImportLanelet2:
      return run_import_lanelet2(line.import);
    case Command::kExportNav2:
      return run_export_nav2(line.export_nav2);
    case Command::kCover:
      return run_cover_command(line.cover);
    case Command::kNone:
      break;
  }
  return kExitBad;  // parse_command_line sets exit_code when no command was given
}

}  // namespace laneplan::cli
