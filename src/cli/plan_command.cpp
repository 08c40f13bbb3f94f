#include "cli/plan_command.hpp"

#include <iostream>

#include "cli/arguments.hpp"
#include "cli/cli_io.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/plan_output.hpp"

namespace laneplan::cli {
namespace {

// More runs than this is a typo, not a benchmark: even at 1 ms a query it would
// take minutes.
constexpr int kMaxRepeat = 100000;

std::string format_result(const std::string& format, const Map& map, const PlanResult& result,
                          const RunTimes& times) {
  if (format == "csv") return plan_to_csv(map, result);
  if (format == "geojson") return plan_to_geojson(map, result);
  return plan_to_json(map, result, times);
}

/// The --svg and --png pictures, with what the request asked drawn in.
void write_pictures(const PlanArgs& args, const Map& map, const PlanResult& result,
                    const PlanRequest& request) {
  if (!args.svg.empty()) write_output(args.svg, render_svg(map, result, request));
  if (args.png.empty()) return;
  PngOptions png;
  png.scale = args.png_scale;
  if (!args.png_region.empty()) png.region = parse_region(args.png_region);
  write_output(args.png, render_png(map, result, request, png));
}

}  // namespace

CLI::App* add_plan_command(CLI::App& app, PlanArgs& plan) {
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
  cmd->footer(kExitCodesFooter);
  return cmd;
}

PlanRequest request_of(const PlanArgs& args) {
  PlanRequest request;
  request.start = parse_pose("--start", args.start, &request.start_heading);
  request.goal = parse_pose("--goal", args.goal, &request.goal_heading);
  for (std::size_t k = 0; k < args.via.size(); ++k)
    request.via.push_back(parse_pose("--via " + std::to_string(k), args.via[k]));
  request.closed_lanes = args.close;
  for (const std::string& b : args.block) request.blocked.push_back(parse_polygon(b));
  validate_blocked(request.blocked);
  return request;
}

void check_plan_arguments(const PlanArgs& args) {
  request_of(args);
  validate(planner_options(args.planner));
  if (!args.png_region.empty()) parse_region(args.png_region);
}

int run_plan_command(const PlanArgs& args) {
  const PlanRequest request = request_of(args);
  const LoadedMap loaded = load_map_file(args.map);
  const Planner planner(loaded.map, planner_options(args.planner));

  // Only plan() is timed (its own PlanTiming): loading and building the map are
  // excluded, and so is freeing the previous run's result.
  std::vector<PlanTiming> timings;
  timings.reserve(args.repeat);
  PlanResult result;
  for (int i = 0; i < args.repeat; ++i) {
    PlanResult run = planner.plan(request);
    timings.push_back(run.timing);
    result = std::move(run);
  }
  const RunTimes times = summarize(timings);

  write_output(args.output, format_result(args.format, *loaded.map, result, times));
  write_pictures(args, *loaded.map, result, request);
  if (result.ok()) return kExitOk;
  std::cerr << "laneplan: no path: " << to_string(result.status)
            << (result.message.empty() ? "" : ": " + result.message) << "\n";
  return kExitNoPath;
}

}  // namespace laneplan::cli
