// Fuzz target: the command line of `laneplan`. The input is split at newlines
// into arguments (argv[0] is "laneplan"); parse_command_line must return for
// any of them (help and version exit 0, bad syntax exits 2, never an
// exception), and check_arguments, which converts every value that needs no
// file exactly as running the command would, may throw UsageError only. No
// file is read or written: a command is never run.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "laneplan/error.hpp"

namespace {

constexpr std::size_t kMaxArgs = 64;

std::vector<std::string> split_lines(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"laneplan"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < kMaxArgs; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(c);
    }
  }
  if (!current.empty() && args.size() < kMaxArgs) args.push_back(current);
  return args;
}

bool finite(const laneplan::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

/// What a plan request that passed check_arguments promises.
void check_plan(const laneplan::cli::PlanArgs& args) {
  const laneplan::PlanRequest r = laneplan::cli::request_of(args);
  if (!finite(r.start) || !finite(r.goal) || r.via.size() != args.via.size()) std::abort();
  for (const laneplan::Pose2& v : r.via) {
    if (!finite(v)) std::abort();
  }
  if (r.blocked.size() != args.block.size()) std::abort();
  if (args.repeat < 1) std::abort();  // CLI11's range check
}

/// What a cover command that passed check_arguments promises.
void check_cover(const laneplan::cli::CoverArgs& args) {
  if (args.lanes.empty() == args.areas.empty()) std::abort();
  if (!(args.width > 0 && args.width <= 100)) std::abort();
  if (!args.lanes.empty() && args.lanes != "all" && args.lanes != "passages") std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = split_lines(data, size);
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const laneplan::cli::CommandLine line =
      laneplan::cli::parse_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
  if (line.exit_code) {
    if (*line.exit_code != 0 && *line.exit_code != 2) std::abort();
    if (*line.exit_code == 2 && err.str().empty()) std::abort();  // a failure says why
    return 0;
  }
  if (line.command == laneplan::cli::Command::kNone) std::abort();
  try {
    laneplan::cli::check_arguments(line);
  } catch (const laneplan::UsageError& e) {
    if (std::string(e.what()).empty()) std::abort();
    return 0;
  }
  if (line.command == laneplan::cli::Command::kPlan) check_plan(line.plan);
  if (line.command == laneplan::cli::Command::kCover) check_cover(line.cover);
  return 0;
}
