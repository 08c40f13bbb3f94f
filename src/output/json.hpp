// The CLI's JSON writer with the times of repeated runs (laneplan plan --repeat).
#pragma once

#include <string>

#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::detail {

/// Planning times of repeated runs, microseconds.
struct RunTimes {
  double median = 0.0, min = 0.0, max = 0.0;
  int runs = 0;
};

/// plan_to_json with the given times in time_us.
std::string plan_to_json(const Map& map, const PlanResult& result, const PathMetrics& metrics,
                         const RunTimes& times);

}  // namespace laneplan::detail
