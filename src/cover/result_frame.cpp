#include "cover/result_frame.hpp"

#include "plan/query_frame.hpp"

namespace laneplan::detail {

void move(LaneTour& tour, Point2 by) {
  move(tour.path, by);
  if (tour.leg_out) move(*tour.leg_out, by);
  if (tour.leg_back) move(*tour.leg_back, by);
}

void move(Mission& mission, Point2 by) {
  move(mission.path, by);
  for (MissionPart& part : mission.parts)
    if (part.transit) move(*part.transit, by);
  for (AreaCoverage& a : mission.areas) {
    for (Ring& cell : a.cells) move(cell, by);
    for (std::vector<Point2>& swath : a.swaths) move(swath, by);
    move(a.uncovered, by);
  }
}

void move(std::optional<Pose2>& start, Point2 by) {
  if (!start) return;
  start->x += by.x;
  start->y += by.y;
}

}  // namespace laneplan::detail
