#include "cli/command_line.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "cli/arguments.hpp"
#include "laneplan/error.hpp"
#include "laneplan/version.hpp"

namespace laneplan::cli {
namespace {

// More runs than this is a typo, not a benchmark: even at 1 ms a query it would
// take minutes.
constexpr int kMaxRepeat = 100000;

constexpr const char* kExitCodes =
    "Exit codes: 0 path found / map valid / picture written, 1 no path, 2 bad map, bad "
    "arguments, unknown intersection or a file that cannot be read or written.";

CLI::App* add_plan(CLI::App& app, PlanArgs& plan) {
  CLI::App* cmd = app.add_subcommand("plan", "Plan a path from --start to --goal on a map.");
  cmd->add_option("map", plan.map, "Map manifest (YAML)")->required();
  cmd->add_option("--start", plan.start, "Start X,Y[,THETA] (metres, radians)")->required();
  cmd->add_option("--goal", plan.goal, "Goal X,Y[,THETA] (metres, radians)")->required();
  cmd->add_option("--format", plan.format, "Output format (default json)")
      ->check(CLI::IsMember({"json", "geojson", "csv"}));
  cmd->add_option("-o,--output", plan.output, "Write the output to FILE instead of stdout");
  cmd->add_option("--svg", plan.svg, "Also draw the map and the path to FILE (SVG)");
  cmd->add_option("--png", plan.png, "Also draw the map and the path to FILE (PNG)");
  cmd->add_option("--png-scale", plan.png_scale, "Pixels per metre of the PNG (default 4)")
      ->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--png-region", plan.png_region,
                  "Draw only MIN_X,MIN_Y,MAX_X,MAX_Y of the map (metres; default: all of it)");
  cmd->add_option("--repeat", plan.repeat, "Plan N times and report the times (default 1)")
      ->check(CLI::Range(1, kMaxRepeat));
  add_planner_flags(*cmd, plan.planner);
  cmd->add_option("--via", plan.via,
                  "Pass through X,Y[,THETA] on the way, in the order given (repeatable)");
  cmd->add_option("--close", plan.close,
                  "Do not travel the lane feature with this id in this query (repeatable)");
  cmd->add_option("--block", plan.block,
                  "Keep robot_radius away from the polygon \"X1,Y1 X2,Y2 X3,Y3 ...\" in this "
                  "query (repeatable)");
  cmd->footer(kExitCodes);
  return cmd;
}

CLI::App* add_render(CLI::App& app, RenderArgs& render) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw a layer of one intersection's potential map (like the paper's Fig. 5).");
  cmd->add_option("map", render.map, "Map manifest (YAML)")->required();
  cmd->add_option("--layer", render.layer, "static, semantic or combined (default combined)")
      ->check(CLI::IsMember({"static", "semantic", "combined"}));
  cmd->add_option("--intersection", render.intersection, "Id of the intersection")->required();
  cmd->add_option("-o,--output", render.output,
                  "Picture file; its extension (.png, .pgm, .svg) chooses the format")
      ->required();
  cmd->add_option("--scale", render.scale, "SVG pixels per metre (default 50)")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->footer(kExitCodes);
  return cmd;
}

CLI::App* add_map_command(CLI::App& app, const char* name, const char* what, std::string& map) {
  CLI::App* cmd = app.add_subcommand(name, what);
  cmd->add_option("map", map, "Map manifest (YAML)")->required();
  cmd->footer(kExitCodes);
  return cmd;
}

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
  s.all.emplace_back(add_plan(app, line.plan), Command::kPlan);
  s.all.emplace_back(
      add_map_command(app, "validate", "List every error and warning of a map, one per line.",
                      line.validate_map),
      Command::kValidate);
  CLI::App* info = add_map_command(app, "info", "Counts, bounds, build time and memory of a map.",
                                   line.info_map);
  info->add_flag("--json", line.info_json, "Print a JSON object");
  s.all.emplace_back(info, Command::kInfo);
  s.all.emplace_back(add_render(app, line.render), Command::kRender);
  const ImportCommands convert =
      add_import_commands(app, line.import, line.export_nav2, kExitCodes);
  s.all.emplace_back(convert.import_nav2, Command::kImportNav2);
  s.all.emplace_back(convert.import_lanelet2, Command::kImportLanelet2);
  s.all.emplace_back(convert.export_nav2, Command::kExportNav2);
  s.all.emplace_back(add_batch_command(app, line.batch), Command::kBatch);
  s.all.emplace_back(add_cover_command(app, line.cover), Command::kCover);
  return s;
}

}  // namespace

CommandLine parse_command_line(int argc, const char* const* argv, std::ostream& out,
                               std::ostream& err) {
  CommandLine line;
  CLI::App app{"laneplan: global path planning on a unidirectional road network.", "laneplan"};
  app.footer(kExitCodes);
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

PlanRequest request_of(const PlanArgs& args) {
  PlanRequest request;
  request.start = parse_pose("--start", args.start);
  request.goal = parse_pose("--goal", args.goal);
  for (std::size_t k = 0; k < args.via.size(); ++k)
    request.via.push_back(parse_pose("--via " + std::to_string(k), args.via[k]));
  request.closed_lanes = args.close;
  for (const std::string& b : args.block) request.blocked.push_back(parse_polygon(b));
  validate_blocked(request.blocked);
  return request;
}

std::string image_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".pgm" && ext != ".svg") {
    throw UsageError("-o " + path + ": unknown picture format \"" + ext +
                     "\" (the file name must end in .png, .pgm or .svg)");
  }
  return ext;
}

void check_arguments(const CommandLine& line) {
  switch (line.command) {
    case Command::kPlan:
      request_of(line.plan);
      validate(planner_options(line.plan.planner));
      if (!line.plan.png_region.empty()) parse_region(line.plan.png_region);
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

}  // namespace laneplan::cli
