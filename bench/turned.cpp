// The demo garage turned, moved and mirrored: the same queries, moved likewise,
// must give the same plans. Prints a Markdown table for docs/testing.md: per copy,
// the reverse pairs, how many Case 1 costs are equal (1e-9 relative), how many
// Case 2 and mixed costs are within 2 %, and the worst ratio.
//
//   build/release/bench/turned [--queries N] [--map MANIFEST] [--grid-only] [--closed]
//
// --grid-only plans with PlannerOptions::line_of_sight off (the grid paths alone).
// --closed closes every lane (properties.closed): every plan is then a fallback
// plan on the whole-map grid, and the columns name where its points lie.
//
// The occupancy image is dropped (it cannot be turned); the static layer is then
// rasterised from the polygons, as for any map without one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

using namespace laneplan;

struct Copy {
  const char* name;
  RigidMotion motion;
  bool six_decimals = false;  ///< coordinates (map and queries) rounded to 1e-6 m
};

double round6(double v) { return std::round(v * 1e6) / 1e6; }
Point2 round6(Point2 p) { return {round6(p.x), round6(p.y)}; }
Pose2 round6(const Pose2& p) { return {round6(p.x), round6(p.y), p.theta}; }

MapData round6(MapData data) {
  for (LaneData& l : data.lanes)
    for (Point2& p : l.points) p = round6(p);
  for (AreaData& a : data.areas)
    for (PolygonData& poly : a.polygons) {
      for (Point2& p : poly.outer) p = round6(p);
      for (Ring& h : poly.holes)
        for (Point2& p : h) p = round6(p);
    }
  return data;
}

struct Query {
  Pose2 start, goal;
  int kind;  // 0: Case 1, 1: Case 2, 2: mixed
};

std::vector<Query> make_queries(const Map& map, std::size_t n) {
  SampleOptions lanes, inside;
  inside.passages = inside.parkings = false;
  inside.intersections = true;
  const auto a = sample_free_points(map, 2 * n, 23, lanes);
  const auto b = sample_free_points(map, 2 * n, 29, inside);
  std::vector<Query> out;
  const auto pose = [](Point2 p) { return Pose2{p.x, p.y, 0}; };
  for (std::size_t i = 0; i + 1 < a.size(); i += 2) out.push_back({pose(a[i]), pose(a[i + 1]), 0});
  for (std::size_t i = 0; i + 1 < b.size(); i += 2) out.push_back({pose(b[i]), pose(b[i + 1]), 1});
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); i += 2)
    out.push_back({pose(i % 4 ? a[i] : b[i]), pose(i % 4 ? b[i] : a[i]), 2});
  return out;
}

struct Tally {
  std::size_t n[3] = {0, 0, 0}, equal[3] = {0, 0, 0}, within2[3] = {0, 0, 0};
  std::size_t status_changed = 0;
  std::size_t same_lanes = 0;  ///< Case 1 plans that travel the same lanes
  double worst[3] = {1, 1, 1};
};

void compare(const PlanResult& a, const PlanResult& b, int kind, Tally& t, const Query& q) {
  ++t.n[kind];
  if (a.status != b.status) {
    ++t.status_changed;
    if (std::getenv("TURNED_VERBOSE"))
      std::fprintf(stderr, "status (%.6f, %.6f) -> (%.6f, %.6f): %s vs %s (%s)\n", q.start.x,
                   q.start.y, q.goal.x, q.goal.y, to_string(a.status), to_string(b.status),
                   b.message.c_str());
    return;
  }
  if (!a.ok()) {
    ++t.equal[kind];
    ++t.within2[kind];
    return;
  }
  if (kind == 0 && a.lanes == b.lanes) ++t.same_lanes;
  const double r = b.cost / a.cost;
  const double dev = std::max(r, 1 / r);
  if (std::abs(b.cost - a.cost) <= 1e-9 * std::max(1.0, a.cost)) {
    ++t.equal[kind];
  } else if (kind == 0 && std::getenv("TURNED_VERBOSE")) {
    std::fprintf(stderr, "cost (%.6f, %.6f) -> (%.6f, %.6f): %.9f vs %.9f\n", q.start.x, q.start.y,
                 q.goal.x, q.goal.y, a.cost, b.cost);
  }
  if (dev <= 1.02)
    ++t.within2[kind];
  else if (std::getenv("TURNED_VERBOSE"))
    std::fprintf(stderr,
                 "kind %d (%.6f, %.6f) -> (%.6f, %.6f): %.6f vs %.6f (%.3f) lanes %zu/%zu\n", kind,
                 q.start.x, q.start.y, q.goal.x, q.goal.y, a.cost, b.cost, dev, a.lanes.size(),
                 b.lanes.size());
  t.worst[kind] = std::max(t.worst[kind], dev);
}

double pct(std::size_t k, std::size_t n) { return n ? 100.0 * k / n : 100.0; }

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 200;
  std::string manifest = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";
  PlannerOptions options;
  bool closed = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--grid-only")) options.line_of_sight = false;
    if (!std::strcmp(argv[i], "--closed")) closed = true;
    if (i + 1 >= argc) continue;
    if (!std::strcmp(argv[i], "--queries")) n = std::strtoul(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--map")) manifest = argv[i + 1];
  }
  MapData data = io::load_map(manifest);
  data.occupancy.reset();
  if (closed)
    for (LaneData& l : data.lanes) l.closed = true;
  const auto base = Map::build(data);
  const Planner pb(base, options);
  const auto queries = make_queries(*base, n);
  std::vector<PlanResult> ref;
  ref.reserve(queries.size());
  for (const Query& q : queries) ref.push_back(pb.plan(q.start, q.goal));
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const std::vector<Copy> copies = {
      {"as drawn", {}},
      {"13°", {13 * kDeg, {0, 0}, false}},
      {"30°", {30 * kDeg, {0, 0}, false}},
      {"41°", {41 * kDeg, {0, 0}, false}},
      {"203°", {203 * kDeg, {0, 0}, false}},
      {"mirrored, 29°", {29 * kDeg, {0, 0}, true}},
      {"UTM-like, 17°", {17 * kDeg, {512345.678, 5412345.678}, false}},
      {"EPSG:3857-like, 77°", {77 * kDeg, {-19876543.21, 20012345.67}, false}},
      {"13°, 6 decimals", {13 * kDeg, {0, 0}, false}, true},
      {"UTM-like 17°, 6 decimals", {17 * kDeg, {512345.678, 5412345.678}, false}, true},
  };
  std::printf(
      "%zu Case 1, Case 2 and mixed queries; %zu lanes, %zu connections, %zu reverse "
      "pairs as drawn\n\n",
      queries.size(), base->stats().lanes, base->stats().connections, base->stats().reverse_pairs);
  if (closed) std::printf("every lane closed: every plan is a fallback plan\n\n");
  std::printf(
      "| copy | lanes / connections / reverse pairs | Case 1 equal | Case 1 same lanes | Case 1 "
      "worst | Case 2 "
      "within 2 %% | Case 2 worst | mixed within 2 %% | mixed worst | status changed |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Copy& c : copies) {
    std::shared_ptr<const Map> map;
    try {
      MapData moved = transformed(data, c.motion);
      map = Map::build(c.six_decimals ? round6(std::move(moved)) : std::move(moved));
    } catch (const std::exception& e) {
      std::printf("| %s | refused: %s |||||||\n", c.name, e.what());
      continue;
    }
    const Planner p(map, options);
    Tally t;
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const Query& q = queries[i];
      Pose2 s = c.motion.apply(q.start), g = c.motion.apply(q.goal);
      if (c.six_decimals) s = round6(s), g = round6(g);
      compare(ref[i], p.plan(s, g), q.kind, t, q);
    }
    std::printf(
        "| %s | %zu / %zu / %zu | %.1f %% | %.1f %% | %.3f | %.1f %% | %.3f | %.1f %% | %.3f | %zu "
        "|\n",
        c.name, map->stats().lanes, map->stats().connections, map->stats().reverse_pairs,
        pct(t.equal[0], t.n[0]), pct(t.same_lanes, t.n[0]), t.worst[0], pct(t.within2[1], t.n[1]),
        t.worst[1], pct(t.within2[2], t.n[2]), t.worst[2], t.status_changed);
  }
  return 0;
}
