#include "cli/cover_command.hpp"

#include <chrono>
#include <cmath>
#include <iostream>

#include "cli/arguments.hpp"
#include "cli/cli_io.hpp"
#include "laneplan/cover_output.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/picture.hpp"

namespace laneplan::cli {
namespace {

constexpr const char* kCoverExitCodes =
    "Exit codes: 0 planned, 1 no tour or mission (no path, a start in an obstacle, ...), 2 a "
    "bad map, an unknown area id, a width out of range or larger than an area, bad arguments, "
    "or a file that cannot be read or written.";

std::optional<double> angle_of(const std::string& text) {
  if (text == "auto") return std::nullopt;
  double deg = 0;
  if (!parse_number(text, deg) || !std::isfinite(deg))
    throw UsageError("--angle \"" + text + "\": not a number of degrees or \"auto\"");
  return deg * M_PI / 180.0;
}

int report(PlanStatus status, const std::string& message) {
  if (status == PlanStatus::kOk) return kExitOk;
  std::cerr << "laneplan: cover: " << to_string(status) << (message.empty() ? "" : ": " + message)
            << "\n";
  return kExitNoPath;
}

}  // namespace

CLI::App* add_cover_command(CLI::App& app, CoverArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "cover",
      "Plan the cleaning: a tour that drives every passage lane (--lanes, or every lane with "
      "--lanes all), or boustrophedon sweeps of areas joined by planned transits (--areas).");
  cmd->add_option("map", args.map, "Map manifest (YAML)")->required();
  CLI::Option* lanes =
      cmd->add_option("--lanes", args.lanes, "Drive every passage lane, or every lane with 'all'")
          ->expected(0, 1)
          ->check(CLI::IsMember({"all", "passages"}));
  // "--lanes" alone asks for the passages.
  cmd->callback([&args, lanes] {
    if (lanes->count() > 0 && args.lanes.empty()) args.lanes = "passages";
  });
  cmd->add_option("--areas", args.areas, "Sweep these areas (ids, comma-separated)")
      ->delimiter(',');
  cmd->add_option("--width", args.width, "Swath spacing, the cleaning width (metres, default 0.7)");
  cmd->add_option("--angle", args.angle,
                  "Swath direction in degrees, or 'auto' (default): fewest turns per area");
  cmd->add_option("--start", args.start, "Start and end at X,Y[,THETA] (metres, radians)");
  cmd->add_option("-o,--output", args.output, "Write the JSON to FILE instead of stdout");
  cmd->add_option("--svg", args.svg, "Also draw the map and the result to FILE (SVG)");
  add_planner_flags(*cmd, args.planner);
  cmd->footer(kCoverExitCodes);
  return cmd;
}

void check_cover_arguments(const CoverArgs& args) {
  const bool lanes = !args.lanes.empty(), areas = !args.areas.empty();
  if (lanes == areas) throw UsageError("cover: give exactly one of --lanes and --areas");
  if (!args.start.empty()) parse_pose("--start", args.start);
  angle_of(args.angle);
  if (!(args.width > 0 && args.width <= 100))
    throw UsageError("--width " + std::to_string(args.width) + ": out of range (0, 100] metres");
  validate(planner_options(args.planner));
}

int run_cover_command(const CoverArgs& args) {
  check_cover_arguments(args);
  const Planner planner(load_map_file(args.map).map, planner_options(args.planner));
  const Map& map = planner.map();
  const auto t0 = std::chrono::steady_clock::now();
  if (!args.lanes.empty()) {
    LaneTourOptions o;
    o.lanes = args.lanes == "all" ? TourLanes::kAll : TourLanes::kPassages;
    if (!args.start.empty()) o.start = parse_pose("--start", args.start);
    const LaneTour tour = plan_lane_tour(planner, o);
    const double ms = ms_since(t0);
    write_output(args.output, tour_to_json(map, tour, ms));
    if (!args.svg.empty()) write_output(args.svg, render_svg(map, tour));
    return report(tour.status, tour.message);
  }
  MissionOptions o;
  o.areas = args.areas;
  o.width = args.width;
  o.angle = angle_of(args.angle);
  if (!args.start.empty()) o.start = parse_pose("--start", args.start);
  const Mission mission = plan_mission(planner, o);
  const double ms = ms_since(t0);
  write_output(args.output, mission_to_json(map, mission, ms));
  if (!args.svg.empty()) write_output(args.svg, render_svg(map, mission));
  return report(mission.status, mission.message);
}

}  // namespace laneplan::cli
