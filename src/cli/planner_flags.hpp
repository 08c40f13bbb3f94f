// The planner flags that `plan`, `batch` and `cover` share, one for every field
// of PlannerOptions, made from planner_option_specs(): the same names, defaults
// and checks on every command, in C++ and in Python.
#pragma once

#include <CLI/CLI.hpp>

#include "laneplan/planner.hpp"

namespace laneplan::cli {

/// The planner options of the command line: PlannerOptions{} with the flags given
/// applied (each checked against its spec while the command line is parsed).
struct PlannerFlags {
  PlannerOptions options;
};

/// Adds a flag for every planner option to a subcommand: the spec's flag, taking
/// a number, an integer or an enum word; a bool's flag takes no value.
void add_planner_flags(CLI::App& cmd, PlannerFlags& flags);

/// The options the flags set.
PlannerOptions planner_options(const PlannerFlags& flags);

}  // namespace laneplan::cli
