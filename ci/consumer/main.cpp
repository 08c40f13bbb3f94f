// Plans on a map built in code, and on the demo garage of laneplan::demo, through
// the public headers only.
#include <cstdio>

#include <laneplan/demo/garage.hpp>
#include <laneplan/demo/sampling.hpp>
#include <laneplan/map.hpp>
#include <laneplan/planner.hpp>
#include <laneplan/version.hpp>

int main() {
  laneplan::MapData data;
  laneplan::AreaData passage;
  passage.kind = laneplan::AreaKind::kPassage;
  passage.id = "P";
  passage.polygons.push_back({{{0, 0}, {20, 0}, {20, 6}, {0, 6}}, {}});
  data.areas.push_back(passage);
  laneplan::LaneData east, west;
  east.id = "east";
  east.points = {{1, 1.5}, {19, 1.5}};
  west.id = "west";
  west.points = {{19, 4.5}, {1, 4.5}};
  data.lanes = {east, west};
  const auto map = laneplan::Map::build(data);
  const laneplan::PlanResult r = laneplan::Planner(map).plan({3, 2, 0}, {15, 4, 0});
  std::printf("consumer of laneplan %s: status=%s length=%.3f points=%zu\n", laneplan::kVersion,
              laneplan::to_string(r.status), r.length, r.path.size());
  if (!r.ok()) return 1;

  laneplan::GarageSpec spec;
  spec.occupancy_resolution = 0;  // the semantic map alone: quick to build
  const auto garage = laneplan::Map::build(laneplan::generate_garage(spec));
  const auto points = laneplan::sample_free_points(*garage, 2, 7);
  if (points.size() != 2) return 1;
  const laneplan::PlanResult g =
      laneplan::Planner(garage).plan({points[0].x, points[0].y, 0}, {points[1].x, points[1].y, 0});
  std::printf("consumer: demo garage %zu lanes, status=%s length=%.3f\n", garage->lane_count(),
              laneplan::to_string(g.status), g.length);
  return g.ok() ? 0 : 1;
}
