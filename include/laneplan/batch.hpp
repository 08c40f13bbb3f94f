// Many queries at once: plan_batch on threads, and the JSON-lines request format
// of `laneplan batch` (docs/batch.md).
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "laneplan/planner.hpp"

namespace laneplan {

struct BatchOptions {
  /// Worker threads, the calling thread among them (with 1, the batch is planned
  /// on the calling thread alone). 0: one per core
  /// (std::thread::hardware_concurrency). Range: [0, 256]. DEFAULT: 0
  int threads = 0;
  /// Called from the calling thread about every 0.5 s with (answered, total),
  /// between the requests it plans itself and while it waits for the others, and
  /// once at the end; run_batch passes (answered, read so far). If it throws, the
  /// threads stop after their current request and the exception is rethrown.
  /// DEFAULT: none
  std::function<void(std::size_t, std::size_t)> progress;
};

/// The answer to one request of a batch.
struct BatchAnswer {
  /// True when plan() refused the request (UsageError: an unknown lane id, a
  /// blocked polygon that is not simple, ...); `message` says why, `result` is empty.
  bool refused = false;
  std::string message;
  PlanResult result;
};

/// Plans every request with planner.plan(request) on options.threads threads
/// (the Map and Planner are shared, read-only). Answers are in request order and
/// equal to planning them one by one. Throws UsageError for threads out of range.
std::vector<BatchAnswer> plan_batch(const Planner& planner,
                                    const std::vector<PlanRequest>& requests,
                                    const BatchOptions& options = {});

/// One line of a request file: {"id": any JSON value, "start": [x, y, theta?],
/// "goal": [x, y, theta?], "via": [[x, y, theta?], ...]?, "close": ["lane id", ...]?,
/// "block": [[[x, y], [x, y], [x, y], ...], ...]?}.
struct RequestLine {
  std::string id_json;  ///< the id as compact JSON text ("null" when absent)
  PlanRequest request;
};

/// Parses one request line. Returns "" and fills `out`, or a message naming the
/// member and what is wrong (`out.id_json` is still set when the id could be read).
/// Never throws.
std::string parse_request_line(const std::string& line, RequestLine& out);

/// What run_batch did.
struct BatchSummary {
  std::size_t lines = 0;         ///< requests read (blank lines are skipped)
  std::size_t bad_requests = 0;  ///< lines answered with status "bad_request"
  std::size_t planned_ok = 0;    ///< answers with status "ok"
};

/// `laneplan batch`: reads request lines from `in`, writes one result line per
/// request to `out` in input order (plan_to_json_line, with its id), a line that is
/// not a valid request as {"id", "line", "status": "bad_request", "message"}.
/// Works in chunks, so a file of any length is read once and never held whole.
BatchSummary run_batch(const Planner& planner, std::istream& in, std::ostream& out,
                       const BatchOptions& options = {});

}  // namespace laneplan
