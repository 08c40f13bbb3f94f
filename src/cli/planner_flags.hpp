// The planner flags that `plan` and `batch` share: the same names, defaults
// and checks on both.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "laneplan/planner.hpp"

namespace laneplan::cli {

/// The planner options of the command line: --intersection-mode, --reverse-mapping,
/// --cut-radius, --no-line-of-sight, --no-fallback, --smooth (the same names,
/// defaults and checks as `plan`'s).
struct PlannerFlags {
  std::string intersection_mode = "exact";
  std::string reverse_mapping = "paper";
  double cut_radius = 0.0;
  bool no_line_of_sight = false;
  bool no_fallback = false;
  bool smooth = false;
};

/// Adds the six flags to a subcommand.
void add_planner_flags(CLI::App& cmd, PlannerFlags& flags);

/// PlannerOptions{} with the flags applied.
PlannerOptions planner_options(const PlannerFlags& flags);

}  // namespace laneplan::cli
