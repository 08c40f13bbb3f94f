// The departures from the paper's Case 2, measured: random queries with start
// and goal inside intersections, planned with one option set as the paper (the
// on-lane joins off: on_lane_tolerance 0; or the grid paths alone:
// line_of_sight false) and with every default; how many change, by how much,
// and that none gets dearer. Prints a Markdown table for docs/design.md.
//
//   build/release/bench/on_lane [--queries N] [--option on_lane|line_of_sight]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

struct Row {
  std::size_t queries = 0, both_ok = 0, changed = 0, dearer = 0;
  std::vector<double> saving;  ///< paper cost - default cost, where it changed
};

Row measure(const std::shared_ptr<const laneplan::Map>& map, std::size_t n,
            const laneplan::PlannerOptions& paper) {
  const laneplan::Planner a(map, paper), b(map);
  laneplan::SampleOptions where;
  where.passages = where.parkings = false;
  where.intersections = true;
  const auto points = laneplan::sample_free_points(*map, 2 * n, 11, where);
  Row row;
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    const laneplan::Pose2 s{points[i].x, points[i].y, 0}, g{points[i + 1].x, points[i + 1].y, 0};
    const auto ra = a.plan(s, g), rb = b.plan(s, g);
    ++row.queries;
    if (!ra.ok() || !rb.ok()) continue;
    ++row.both_ok;
    if (rb.cost > ra.cost + 1e-9) ++row.dearer;
    if (rb.cost < ra.cost - 1e-9) {
      ++row.changed;
      row.saving.push_back(ra.cost - rb.cost);
    }
  }
  std::sort(row.saving.begin(), row.saving.end());
  return row;
}

void print(const char* name, const Row& r) {
  const auto at = [&](double q) {
    return r.saving.empty() ? 0.0 : r.saving[static_cast<std::size_t>(q * (r.saving.size() - 1))];
  };
  std::printf("| %s | %zu | %zu | %zu (%.2f%%) | %.4f / %.4f | %zu |\n", name, r.queries, r.both_ok,
              r.changed, r.both_ok ? 100.0 * r.changed / r.both_ok : 0.0, at(0.5),
              r.saving.empty() ? 0.0 : r.saving.back(), r.dearer);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000;
  laneplan::PlannerOptions paper;
  paper.on_lane_tolerance = 0.0;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--queries") == 0) n = std::strtoul(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--option") == 0 && std::strcmp(argv[i + 1], "line_of_sight") == 0) {
      paper.on_lane_tolerance = laneplan::PlannerOptions{}.on_lane_tolerance;
      paper.line_of_sight = false;
    }
  }
  const std::string root = LANEPLAN_SOURCE_DIR;
  std::printf(
      "| map | queries | both ok | cheaper with the default | saving median / max (cost) | dearer "
      "|\n");
  std::printf("|---|---|---|---|---|---|\n");
  print("demo garage",
        measure(laneplan::Map::build(laneplan::io::load_map(root + "/data/garage/garage.yaml")), n,
                paper));
  const std::string graph = root + "/../shared/data/nav2/warehouse_graph.geojson";
  if (std::filesystem::exists(graph)) {
    laneplan::import::Nav2Options o;
    o.occupancy = root + "/../shared/data/nav2/warehouse.yaml";
    laneplan::MapData data;
    laneplan::import::import_nav2(graph, o, data);
    print("Nav2 warehouse (imported)", measure(laneplan::Map::build(std::move(data)), n, paper));
  }
  return 0;
}
