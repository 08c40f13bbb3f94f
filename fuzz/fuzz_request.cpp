// Fuzz target: parse_request_line, the request-line parser of `laneplan batch`,
// and, for a line that parses, Planner::plan on a small demo garage built once
// and the answer line: so the planner is under the fuzzer too. The parser never
// throws; plan may throw UsageError only (an unknown lane id, a polygon that is
// not simple); every answer and bad_request line is JSON.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "batch/request_json.hpp"
#include "laneplan/batch.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/map.hpp"
#include "laneplan/plan_output.hpp"
#include "laneplan/planner.hpp"

namespace {

const laneplan::Planner& planner() {
  static const laneplan::Planner p = [] {
    laneplan::GarageSpec spec;  // 30 x 40 m, one cross and two long passages' worth
    spec.width = 30;
    spec.length = 40;
    spec.long_passages = 2;
    spec.cross_passages = 2;
    spec.occupancy_resolution = 0.1;
    return laneplan::Planner(laneplan::Map::build(laneplan::generate_garage(spec)));
  }();
  return p;
}

bool finite(const laneplan::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

/// What the parser promises of a request it accepted.
void check_request(const laneplan::PlanRequest& r) {
  if (!finite(r.start) || !finite(r.goal)) std::abort();
  if (r.via.size() > laneplan::detail::kMaxViaPoints) std::abort();
  for (const auto& v : r.via) {
    if (!finite(v)) std::abort();
  }
  if (r.closed_lanes.size() > laneplan::detail::kMaxClosedLanes) std::abort();
  if (r.blocked.size() > laneplan::detail::kMaxBlockedPolygons) std::abort();
  for (const auto& ring : r.blocked) {
    if (ring.size() < 3 || ring.size() > laneplan::detail::kMaxPolygonVertices) std::abort();
    for (const auto& p : ring) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  laneplan::RequestLine request;
  const std::string error = laneplan::parse_request_line(line, request);
  if (!nlohmann::json::accept(request.id_json)) std::abort();
  if (!error.empty()) {
    const laneplan::PlanRequest& r = request.request;
    if (!r.via.empty() || !r.closed_lanes.empty() || !r.blocked.empty()) std::abort();
    if (!nlohmann::json::accept(laneplan::detail::bad_request_line(request.id_json, 1, error))) {
      std::abort();
    }
    return 0;
  }
  check_request(request.request);
  try {
    const laneplan::PlanResult result = planner().plan(request.request);
    if (result.ok() && result.path.empty()) std::abort();
    const std::string answer =
        laneplan::plan_to_json_line(planner().map(), result, request.id_json);
    if (!nlohmann::json::accept(answer)) std::abort();
  } catch (const laneplan::UsageError&) {
    // An unknown lane id or a polygon that is not simple: a bad_request line.
  }
  return 0;
}
