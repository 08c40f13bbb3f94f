#include "baselines/ours.hpp"

namespace laneplan::baselines {

Status status_of(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return Status::kOk;
    case PlanStatus::kStartOutsideMap:
    case PlanStatus::kStartInObstacle:
    case PlanStatus::kStartNotMappable:
      return Status::kInvalidStart;
    case PlanStatus::kGoalOutsideMap:
    case PlanStatus::kGoalInObstacle:
    case PlanStatus::kGoalNotMappable:
      return Status::kInvalidGoal;
    case PlanStatus::kNoPath:
    case PlanStatus::kViaOutsideMap:  // the comparison plans start to goal only
    case PlanStatus::kViaInObstacle:
    case PlanStatus::kViaNotMappable:
      return Status::kNoPath;
  }
  return Status::kNoPath;
}

OursPlanner::OursPlanner(std::shared_ptr<const Map> map, PlannerOptions options)
    : planner_(std::move(map), options) {}

PlanOutput OursPlanner::plan(const Pose2& start, const Pose2& goal) {
  last_ = planner_.plan(start, goal);
  PlanOutput out;
  out.status = status_of(last_.status);
  // The path is moved out; the library's result keeps the rest (timings, case).
  if (last_.ok()) out.path = std::move(last_.path);
  return out;
}

}  // namespace laneplan::baselines
