// The route as driven (laneplan/route.hpp), checked against the plan: per leg,
// the steps are in a legal order (the start's access first, the goal's last, a
// gap only between two lanes, a leg off the network alone), consecutive lane
// steps are the same piece or a successor, and the lengths add up to the leg's
// length; the legs' steps add up to the plan's. For unsmoothed plans.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/route.hpp"

namespace laneplan::test {

inline std::string leg_route_is_driven(const Map& map, const PlanLeg& leg, std::size_t k) {
  const std::vector<RouteStep> steps = driven_route(map, leg);
  std::ostringstream why;
  why << "leg " << k << " route: ";
  double sum = 0;
  LaneIndex last = kNoLane;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const RouteStep& s = steps[i];
    sum += s.length;
    const bool first = i == 0, final = i + 1 == steps.size();
    const bool prev_lane = !first && steps[i - 1].kind == RouteStepKind::kLane;
    const bool next_lane = !final && steps[i + 1].kind == RouteStepKind::kLane;
    switch (s.kind) {
      case RouteStepKind::kStartAccess:
        if (!first) return why.str() + "a start access after step 0";
        break;
      case RouteStepKind::kGoalAccess:
        if (!final) return why.str() + "a goal access before the last step";
        break;
      case RouteStepKind::kOffNetwork:
        if (steps.size() != 1) return why.str() + "an off-network part among other steps";
        break;
      case RouteStepKind::kGap:
        if (!prev_lane || !next_lane) return why.str() + "a gap not between two lanes";
        break;
      case RouteStepKind::kLane: {
        if (last != kNoLane && last != s.lane) {
          const auto& next = map.successors(last);
          if (std::find(next.begin(), next.end(), s.lane) == next.end()) {
            why << "step " << i << " (lane " << map.lane(s.lane).name << ") follows "
                << map.lane(last).name << ", not a successor";
            return why.str();
          }
        }
        last = s.lane;
        break;
      }
    }
  }
  if (std::abs(sum - leg.length) > 1e-6 * std::max(1.0, leg.length)) {
    why << "steps add up to " << sum << " m, the leg's length is " << leg.length;
    return why.str();
  }
  return "";
}

inline std::string route_is_driven(const Map& map, const PlanResult& r) {
  if (!r.ok()) return driven_route(map, r).empty() ? "" : "a failed plan with a route";
  double sum = 0;
  for (std::size_t k = 0; k < r.legs.size(); ++k) {
    const std::string why = leg_route_is_driven(map, r.legs[k], k);
    if (!why.empty()) return why;
    for (const RouteStep& s : driven_route(map, r.legs[k])) sum += s.length;
  }
  if (std::abs(sum - r.length) > 1e-6 * std::max(1.0, r.length)) {
    std::ostringstream why;
    why << "route adds up to " << sum << " m, the plan's length is " << r.length;
    return why.str();
  }
  return "";
}

}  // namespace laneplan::test
