// Path metrics of Sec. IV (docs/design.md §3.12): the same code scores every planner.
#pragma once

#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

// PathMetrics is declared in laneplan/planner.hpp: PlanResult::metrics holds one.

/// Metrics of a path of poses. For each point the closest lane is every lane within
/// 1e-5 m of the minimum; theta_e takes the smallest angle among them, so the
/// result does not depend on feature order. Empty path: all zero. No lane: d_e and
/// theta_e are NaN (written as null in JSON and "n/a" in text).
PathMetrics compute_metrics(const Map& map, const std::vector<Pose2>& path);
PathMetrics compute_metrics(const Map& map, const Path& path);

/// |a - b| wrapped to [0, pi].
double angle_difference(double a, double b);

}  // namespace laneplan
