// `laneplan validate MAP`: every error and warning of a map, one a line.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace laneplan::cli {

/// Registers `validate` with its map argument; the handle says whether it was chosen.
CLI::App* add_validate_command(CLI::App& app, std::string& map);

/// 0 without errors (warnings allowed), 2 with; the counts on stderr.
int run_validate_command(const std::string& path);

}  // namespace laneplan::cli
