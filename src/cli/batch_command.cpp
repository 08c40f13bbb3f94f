#include "cli/batch_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <thread>

#include "cli/cli_io.hpp"
#include "laneplan/batch.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

namespace laneplan::cli {
namespace {

constexpr const char* kBatchExitCodes =
    "Exit codes: 0 every line was a request (each answered with its status, no_path "
    "included), 2 a line was a bad_request (answered with its line number), or a bad map, "
    "bad arguments or a file that cannot be read or written.";

/// An input file, or a UsageError naming it ("-": stdin).
std::unique_ptr<std::istream> open_input(const std::string& path) {
  if (path == "-") return nullptr;
  check_readable(path);
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*in) throw UsageError("cannot read " + path + ": " + std::strerror(errno));
  return in;
}

void print_progress(std::size_t answered, std::size_t read) {
  std::fprintf(stderr, "\rlaneplan batch: %zu requests answered, %zu read", answered, read);
  std::fflush(stderr);
}

}  // namespace

CLI::App* add_batch_command(CLI::App& app, BatchArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Plan every request of a JSON-lines file (one {\"id\", \"start\", \"goal\", \"via\", "
      "\"close\", \"block\"} object a line) on threads; one answer line each, in order.");
  cmd->add_option("map", args.map, "Map manifest (YAML)")->required();
  cmd->add_option("--queries", args.queries, "Request file, one JSON object a line ('-': stdin)")
      ->required();
  cmd->add_option("--threads", args.threads,
                  "Worker threads (default 0: one per core, here " +
                      std::to_string(std::max(1U, std::thread::hardware_concurrency())) + ")")
      ->check(CLI::Range(0, 256));
  cmd->add_option("-o,--output", args.output, "Write the answer lines to FILE instead of stdout");
  add_planner_flags(*cmd, args.planner);
  cmd->footer(kBatchExitCodes);
  return cmd;
}

int run_batch_command(const BatchArgs& args) {
  // The map first, as every command does, so a missing map is named before a query
  // file that is missing too.
  check_readable(args.map);
  const std::unique_ptr<std::istream> file = open_input(args.queries);
  std::istream& in = file ? *file : std::cin;
  const Planner planner(Map::build(io::load_map(args.map)), planner_options(args.planner));

  std::ofstream file_out;
  if (!args.output.empty()) {
    file_out.open(args.output, std::ios::binary | std::ios::trunc);
    if (!file_out) throw UsageError("cannot write " + args.output + ": " + std::strerror(errno));
  }
  std::ostream& out = args.output.empty() ? std::cout : file_out;
  const std::string out_name = args.output.empty() ? "stdout" : args.output;

  BatchOptions options;
  options.threads = args.threads;
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  if (tty) options.progress = print_progress;
  BatchSummary summary;
  try {
    summary = run_batch(planner, in, out, options);
  } catch (const Error&) {
    if (tty) std::fputc('\n', stderr);
    if (!out) throw UsageError("cannot write " + out_name + ": " + std::strerror(errno));
    if (in.bad()) throw UsageError("cannot read " + args.queries + ": " + std::strerror(errno));
    throw;
  }
  if (!args.output.empty()) {
    file_out.close();
    if (!file_out) throw UsageError("cannot write " + args.output + ": " + std::strerror(errno));
  }
  if (tty) std::fputc('\n', stderr);
  std::cerr << "laneplan: batch: " << summary.lines << " requests: " << summary.planned_ok
            << " ok, " << summary.lines - summary.planned_ok - summary.bad_requests
            << " with another status, " << summary.bad_requests << " bad_request\n";
  return summary.bad_requests > 0 ? kExitBad : kExitOk;
}

}  // namespace laneplan::cli
