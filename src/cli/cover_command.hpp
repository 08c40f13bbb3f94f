// `laneplan cover MAP --lanes [all] | --areas ID[,ID]... [--width W] [--angle DEG|auto]
// [--start X,Y] [-o FILE] [--svg FILE]` (docs/coverage.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/planner_flags.hpp"
#include "laneplan/coverage.hpp"

namespace laneplan::cli {

struct CoverArgs {
  std::string map;
  std::string lanes;               ///< "passages" or "all"; empty: not asked for
  std::vector<std::string> areas;  ///< --areas ids
  double width = 0.7;              ///< metres
  std::string angle = "auto";      ///< degrees or "auto"
  std::string start;               ///< X,Y[,THETA]; empty: none
  std::string output;              ///< JSON; empty: stdout
  std::string svg;
  PlannerFlags planner;  ///< for the transits and the legs to and from the start
};

/// Registers `cover`; the returned handle says whether it was chosen.
CLI::App* add_cover_command(CLI::App& app, CoverArgs& args);

/// The checks that need no file: exactly one of --lanes and --areas, a finite
/// --angle, a valid --start. Throws UsageError.
void check_cover_arguments(const CoverArgs& args);

/// 0 planned, 1 a status other than ok (no path, a start in an obstacle, ...);
/// a bad map, id or width throws (laneplan::Error), which main reports with exit 2.
int run_cover_command(const CoverArgs& args);

}  // namespace laneplan::cli
