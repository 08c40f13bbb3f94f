// `laneplan batch MAP --queries Q.jsonl [--threads N] [-o R.jsonl]` (docs/batch.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "cli/planner_flags.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::cli {

struct BatchArgs {
  std::string map;
  std::string queries;  ///< Q.jsonl; "-": stdin
  std::string output;   ///< R.jsonl; empty: stdout
  int threads = 0;      ///< 0: one per core
  PlannerFlags planner;
};

/// Registers `batch`; the returned handle says whether it was chosen.
CLI::App* add_batch_command(CLI::App& app, BatchArgs& args);

/// 0 when every line was a valid request (whatever its status), 2 when a line
/// was a bad_request. A map or file that cannot be used throws (laneplan::Error,
/// naming the file), which main reports with exit 2.
int run_batch_command(const BatchArgs& args);

}  // namespace laneplan::cli
