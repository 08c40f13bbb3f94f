// `laneplan info MAP [--json]`: counts, bounds, build time and memory of a map.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace laneplan::cli {

struct InfoArgs {
  std::string map;
  bool json = false;  ///< a JSON object instead of lines of text
};

/// Registers `info`; the handle says whether it was chosen.
CLI::App* add_info_command(CLI::App& app, InfoArgs& args);

/// Prints the figures on stdout; 0.
int run_info_command(const InfoArgs& args);

}  // namespace laneplan::cli
