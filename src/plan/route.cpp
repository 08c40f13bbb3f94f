#include "laneplan/route.hpp"

#include "core/geometry.hpp"

namespace laneplan {

using detail::distance;

const char* to_string(RouteStepKind kind) {
  switch (kind) {
    case RouteStepKind::kLane:
      return "lane";
    case RouteStepKind::kStartAccess:
      return "start_access";
    case RouteStepKind::kGap:
      return "gap";
    case RouteStepKind::kGoalAccess:
      return "goal_access";
    case RouteStepKind::kOffNetwork:
      return "off_network";
  }
  return "?";
}

namespace {

double polyline_length(const std::vector<Point2>& poly) {
  double sum = 0;
  for (std::size_t k = 1; k < poly.size(); ++k) sum += distance(poly[k - 1], poly[k]);
  return sum;
}

void add(std::vector<RouteStep>& out, RouteStepKind kind, double length, LaneIndex lane = kNoLane) {
  if (length > 0) out.push_back({kind, lane, length});
}

/// The lanes of a leg that reached the network: its first lane from the start's
/// match (the start cut's end), the gaps and whole lanes between, the last lane
/// up to the goal's match (the goal cut's start), as assembly.cpp lays them out.
void lane_steps(const Map& map, const PlanLeg& leg, std::vector<RouteStep>& out) {
  const Point2 ms = leg.start_cut.back(), mg = leg.goal_cut.front();
  const std::vector<LaneIndex>& lanes = leg.lanes;
  if (lanes.size() == 1) {
    add(out, RouteStepKind::kLane, distance(ms, mg), lanes.front());
    return;
  }
  add(out, RouteStepKind::kLane, distance(ms, map.lane(lanes.front()).end), lanes.front());
  for (std::size_t k = 1; k < lanes.size(); ++k) {
    const Lane& a = map.lane(lanes[k - 1]);
    const Lane& b = map.lane(lanes[k]);
    add(out, RouteStepKind::kGap, distance(a.end, b.start));
    add(out, RouteStepKind::kLane, k + 1 < lanes.size() ? b.length : distance(b.start, mg),
        b.index);
  }
}

}  // namespace

std::vector<RouteStep> driven_route(const Map& map, const PlanLeg& leg) {
  std::vector<RouteStep> out;
  if (leg.status != PlanStatus::kOk) return out;
  if (leg.lanes.empty() || leg.start_cut.empty() || leg.goal_cut.empty()) {
    // One intersection's direct path is the start cut; the fallback keeps none.
    const double cuts = polyline_length(leg.start_cut) + polyline_length(leg.goal_cut);
    add(out, RouteStepKind::kOffNetwork,
        leg.plan_case == PlanCase::kFallback || cuts == 0 ? leg.length : cuts);
    return out;
  }
  add(out, RouteStepKind::kStartAccess, polyline_length(leg.start_cut));
  lane_steps(map, leg, out);
  add(out, RouteStepKind::kGoalAccess, polyline_length(leg.goal_cut));
  return out;
}

std::vector<RouteStep> driven_route(const Map& map, const LaneTour& tour) {
  std::vector<RouteStep> out;
  if (!tour.ok()) return out;
  const std::size_t skip_out = tour.leg_out ? tour.leg_out->lanes.size() : 0;
  const std::size_t skip_back = tour.leg_back ? tour.leg_back->lanes.size() : 0;
  if (tour.leg_out) out = driven_route(map, *tour.leg_out);
  // The tour's own lanes sit between the legs' in tour.lanes.
  const std::size_t first = skip_out, last = tour.lanes.size() - skip_back;
  for (std::size_t k = first; k < last; ++k) {
    const Lane& a = map.lane(tour.lanes[k]);
    add(out, RouteStepKind::kLane, a.length, a.index);
    // A closed tour joins its last lane to its first; with a start the leg back does.
    if (k + 1 == last && tour.leg_back) break;
    const Lane& b = map.lane(tour.lanes[k + 1 < last ? k + 1 : first]);
    add(out, RouteStepKind::kGap, distance(a.end, b.start));
  }
  if (tour.leg_back) {
    const std::vector<RouteStep> back = driven_route(map, *tour.leg_back);
    out.insert(out.end(), back.begin(), back.end());
  }
  return out;
}

std::vector<RouteStep> driven_route(const Map& map, const PlanResult& result) {
  std::vector<RouteStep> out;
  if (!result.ok()) return out;
  for (const PlanLeg& leg : result.legs) {
    const std::vector<RouteStep> steps = driven_route(map, leg);
    out.insert(out.end(), steps.begin(), steps.end());
  }
  return out;
}

}  // namespace laneplan
