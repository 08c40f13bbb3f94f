#include "plan/query_frame.hpp"

#include "core/geometry.hpp"

namespace laneplan::detail {

void move(Path& path, Point2 by) {
  for (PathPoint& p : path) {
    p.x += by.x;
    p.y += by.y;
  }
}

namespace {
void move_pose(Pose2& p, Point2 by) {
  p.x += by.x;
  p.y += by.y;
}
}  // namespace

PlanRequest moved(PlanRequest request, Point2 by) {
  move_pose(request.start, by);
  move_pose(request.goal, by);
  for (Pose2& v : request.via) move_pose(v, by);
  for (Ring& r : request.blocked) move(r, by);
  return request;
}

void move(PlanResult& result, Point2 by) {
  move(result.path, by);
  move(result.start_cut, by);
  move(result.goal_cut, by);
  for (PlanLeg& leg : result.legs) {
    move(leg.start_cut, by);
    move(leg.goal_cut, by);
  }
  for (PlanWarning& w : result.warnings) w.where = w.where + by;
}

}  // namespace laneplan::detail
