// Plans on a map built in code through the installed headers only.
#include <cstdio>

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
  return r.ok() ? 0 : 1;
}
