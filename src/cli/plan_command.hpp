// `laneplan plan MAP --start X,Y[,THETA] --goal X,Y[,THETA] [--via X,Y]... [--close ID]...
// [--block "X1,Y1 X2,Y2 X3,Y3"]... [--format json|geojson|csv] [-o FILE] [--svg FILE]
// [--png FILE] [--repeat N] [planner flags]` (docs/planning.md, docs/output.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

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

/// Registers `plan`; the returned handle says whether it was chosen.
CLI::App* add_plan_command(CLI::App& app, PlanArgs& plan);

/// The request of `plan`: its poses, via-points, closures and polygons.
PlanRequest request_of(const PlanArgs& args);

/// The checks that need no file: the request, the planner options, --png-region.
/// Throws UsageError.
void check_plan_arguments(const PlanArgs& args);

/// 0 a path, 1 no path (the status on stderr); the result goes to -o or stdout.
int run_plan_command(const PlanArgs& args);

}  // namespace laneplan::cli
