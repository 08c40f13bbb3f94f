// Tests of the garage generator (laneplan/demo/garage.hpp). Every property is computed here
// from the generated MapData alone (point-in-polygon, Eq. (2) by brute force),
// not through the library's own geometry, so the tests also hold the map to what
// the loader and the road network will assume. Only the parked-car tests also
// build the map (Map::build, network_diagnostics) to see that every lane stays
// usable, as the planner will.
//
// The default garage, seen from above (not to scale; # wall, = passage, X
// intersection, . parking, o pillar on the midline of back-to-back rows):
//
//   #######################
//   #.....................#
//   #..X=====X=====X=====X#..   cross passage 3
//   #..|  .o.|  .o.|  .o.|#
//   #..|  .o.|  .o.|  .o.|#     long passages 1..4 run along y
//   #..X=====X=====X=====X#     cross passage 2
//   #..|  .o.|  .o.|  .o.|#
//   #..X=====X=====X=====X#     cross passage 1
//   #.....................#
//   #######################
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/validate.hpp"
#include "temp_dir.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::kPi;

constexpr double kEps = 1e-9;  // boundary tolerance of the point tests, metres

// --- small geometry oracle -----------------------------------------------------------

enum class Where { kOutside, kBoundary, kInside };

double segment_point_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

/// Even-odd test of one ring, with points within kEps of an edge reported apart.
Where locate_in_ring(Point2 p, const Ring& ring) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 a = ring[j], b = ring[i];
    if (segment_point_distance(p, a, b) <= kEps) return Where::kBoundary;
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside ? Where::kInside : Where::kOutside;
}

Where locate(Point2 p, const PolygonData& polygon) {
  Where w = locate_in_ring(p, polygon.outer);
  if (w != Where::kInside) return w;
  for (const Ring& hole : polygon.holes) {
    const Where h = locate_in_ring(p, hole);
    if (h == Where::kBoundary) return Where::kBoundary;
    if (h == Where::kInside) return Where::kOutside;
  }
  return Where::kInside;
}

Where locate(Point2 p, const AreaData& area) {
  Where best = Where::kOutside;
  for (const PolygonData& polygon : area.polygons) best = std::max(best, locate(p, polygon));
  return best;
}

double cross(Point2 o, Point2 a, Point2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  return cross(a, b, c) * cross(a, b, d) < 0 && cross(c, d, a) * cross(c, d, b) < 0;
}

double segment_distance(Point2 a, Point2 b, Point2 c, Point2 d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({segment_point_distance(a, c, d), segment_point_distance(b, c, d),
                   segment_point_distance(c, a, b), segment_point_distance(d, a, b)});
}

/// Distance from segment ab to the solid area (0 when it touches or enters it).
double distance_to_area(Point2 a, Point2 b, const AreaData& area) {
  if (locate(a, area) != Where::kOutside) return 0.0;
  double best = 1e300;
  for (const PolygonData& polygon : area.polygons) {
    auto ring_distance = [&](const Ring& ring) {
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        best = std::min(best, segment_distance(a, b, ring[j], ring[i]));
      }
    };
    ring_distance(polygon.outer);
    for (const Ring& hole : polygon.holes) ring_distance(hole);
  }
  return best;
}

double heading(Point2 a, Point2 b) { return std::atan2(b.y - a.y, b.x - a.x); }

double angle_between(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2 * kPi);
  return d > kPi ? 2 * kPi - d : d;
}

// --- helpers over MapData --------------------------------------------------------------

GarageSpec without_grid(GarageSpec spec) {
  spec.occupancy_resolution = 0.0;
  return spec;
}

int count_kind(const MapData& map, AreaKind kind) {
  return static_cast<int>(std::count_if(map.areas.begin(), map.areas.end(),
                                        [&](const AreaData& a) { return a.kind == kind; }));
}

bool passable(const AreaData& area) { return area.kind != AreaKind::kObstacle; }

bool intersection_lane(const LaneData& lane) { return lane.id.rfind("X-", 0) == 0; }

bool same_map(const MapData& a, const MapData& b) {
  if (a.name != b.name || a.areas.size() != b.areas.size() || a.lanes.size() != b.lanes.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.areas.size(); ++k) {
    const AreaData &x = a.areas[k], &y = b.areas[k];
    if (x.kind != y.kind || x.id != y.id || x.feature_index != y.feature_index ||
        x.polygons.size() != y.polygons.size()) {
      return false;
    }
    for (std::size_t p = 0; p < x.polygons.size(); ++p) {
      if (x.polygons[p].outer != y.polygons[p].outer ||
          x.polygons[p].holes != y.polygons[p].holes) {
        return false;
      }
    }
  }
  for (std::size_t k = 0; k < a.lanes.size(); ++k) {
    const LaneData &x = a.lanes[k], &y = b.lanes[k];
    if (x.id != y.id || x.points != y.points || x.closed != y.closed ||
        x.speed_limit != y.speed_limit || x.feature_index != y.feature_index) {
      return false;
    }
  }
  if (a.occupancy.has_value() != b.occupancy.has_value()) return false;
  return !a.occupancy || (a.occupancy->cells == b.occupancy->cells &&
                          a.occupancy->frame.width == b.occupancy->frame.width &&
                          a.occupancy->frame.height == b.occupancy->frame.height);
}

/// Eq. (2) by brute force over every two-node lane: each lane end must have a
/// successor start (another polyline's first vertex or the next piece) within
/// connect_distance and connect_angle_deg, each lane start a predecessor end.
void expect_connected(const MapData& map) {
  struct Piece {
    Point2 s, e;
    double theta;
    const LaneData* lane;
    std::size_t k;
  };
  std::vector<Piece> pieces;
  for (const LaneData& lane : map.lanes) {
    for (std::size_t k = 0; k + 1 < lane.points.size(); ++k) {
      pieces.push_back({lane.points[k], lane.points[k + 1],
                        heading(lane.points[k], lane.points[k + 1]), &lane, k});
    }
  }
  const double d_min = map.parameters.connect_distance;
  const double a_min = map.parameters.connect_angle_deg * kPi / 180.0;
  for (const Piece& i : pieces) {
    bool has_next = false, has_prev = false;
    for (const Piece& j : pieces) {
      if (&i == &j) continue;
      const bool next = std::hypot(j.s.x - i.e.x, j.s.y - i.e.y) < d_min &&
                        angle_between(j.theta, i.theta) < a_min;
      const bool prev = std::hypot(j.e.x - i.s.x, j.e.y - i.s.y) < d_min &&
                        angle_between(j.theta, i.theta) < a_min;
      has_next = has_next || next;
      has_prev = has_prev || prev;
    }
    EXPECT_TRUE(has_next) << i.lane->id << " piece " << i.k << " has no successor";
    EXPECT_TRUE(has_prev) << i.lane->id << " piece " << i.k << " has no predecessor";
  }
}

void expect_lanes_clear(const MapData& map) {
  const double need = map.parameters.robot_radius + 0.3;
  for (const AreaData& area : map.areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const LaneData& lane : map.lanes) {
      for (std::size_t k = 0; k + 1 < lane.points.size(); ++k) {
        const double d = distance_to_area(lane.points[k], lane.points[k + 1], area);
        EXPECT_GE(d, need - 1e-9) << lane.id << " piece " << k << " passes " << area.id;
      }
    }
  }
}

void expect_vertices_in_areas(const MapData& map) {
  for (const LaneData& lane : map.lanes) {
    for (const Point2& p : lane.points) {
      const bool in_some = std::any_of(map.areas.begin(), map.areas.end(), [&](const AreaData& a) {
        return passable(a) && locate(p, a) != Where::kOutside;
      });
      EXPECT_TRUE(in_some) << lane.id << " vertex (" << p.x << ", " << p.y << ")";
    }
  }
}

/// Samples a grid of points inside the walls (offset so they rarely fall on an
/// edge): each lies in exactly one passable area, up to boundary ties.
void expect_tiling(const MapData& map, const GarageSpec& spec, double step) {
  const double lo = spec.wall_thickness;
  int checked = 0;
  for (double y = lo + 0.0137; y < spec.length - lo; y += step) {
    for (double x = lo + 0.0113; x < spec.width - lo; x += step) {
      int inside = 0;
      bool tie = false;
      for (const AreaData& area : map.areas) {
        if (!passable(area)) continue;
        const Where w = locate({x, y}, area);
        inside += w == Where::kInside;
        tie = tie || w == Where::kBoundary;
      }
      if (tie) continue;
      ++checked;
      ASSERT_EQ(inside, 1) << "point (" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(checked, 100);
  // Nothing passable reaches into the walls or beyond.
  for (const AreaData& area : map.areas) {
    if (!passable(area)) continue;
    for (const Point2& p : area.polygons[0].outer) {
      EXPECT_GE(p.x, lo - 1e-9);
      EXPECT_LE(p.x, spec.width - lo + 1e-9);
      EXPECT_GE(p.y, lo - 1e-9);
      EXPECT_LE(p.y, spec.length - lo + 1e-9);
    }
  }
}

// --- tests ---------------------------------------------------------------------------------

TEST(GarageTest, SameSpecGivesSameMapAndText) {
  const MapData a = generate_garage(GarageSpec{}), b = generate_garage(GarageSpec{});
  EXPECT_TRUE(same_map(a, b));
  EXPECT_EQ(io::semantic_to_geojson(a), io::semantic_to_geojson(b));
}

TEST(GarageTest, DefaultCounts) {
  const GarageSpec spec;
  const MapData map = generate_garage(without_grid(spec));
  const int n = spec.long_passages, m = spec.cross_passages;
  EXPECT_EQ(count_kind(map, AreaKind::kIntersection), 12);
  EXPECT_EQ(count_kind(map, AreaKind::kIntersection), n * m);
  EXPECT_EQ(count_kind(map, AreaKind::kPassage), n * (m - 1) + m * (n - 1));
  EXPECT_GT(count_kind(map, AreaKind::kParking), 0);
  EXPECT_GT(count_kind(map, AreaKind::kObstacle), 1);  // the walls and pillars

  // Intersection lanes by intersection: through ("-N-N") and turning ones.
  std::map<std::string, std::pair<int, int>> by_intersection;  // id -> (through, turns)
  for (const LaneData& lane : map.lanes) {
    if (!intersection_lane(lane)) continue;
    const std::string x = lane.id.substr(0, lane.id.size() - 4);
    const bool through = lane.id.back() == lane.id[lane.id.size() - 3];
    (through ? by_intersection[x].first : by_intersection[x].second)++;
  }
  EXPECT_EQ(static_cast<int>(by_intersection.size()), n * m);
  int both = 0;
  for (const auto& [id, counts] : by_intersection) both += counts.first > 0 && counts.second > 0;
  EXPECT_GE(both, 6);
  // No U-turns: 4-way 4x3 lanes, T-junction 3x2, L-corner 2x1.
  EXPECT_EQ(by_intersection["X-2-2"].first + by_intersection["X-2-2"].second, 12);
  EXPECT_EQ(by_intersection["X-2-1"].first + by_intersection["X-2-1"].second, 6);
  EXPECT_EQ(by_intersection["X-1-1"].first + by_intersection["X-1-1"].second, 2);
  // Two lanes per passage segment, each split into pieces of at most 10 m.
  int passage_lanes = 0;
  for (const LaneData& lane : map.lanes) {
    if (intersection_lane(lane)) continue;
    ++passage_lanes;
    for (std::size_t k = 0; k + 1 < lane.points.size(); ++k) {
      const Point2 a = lane.points[k], b = lane.points[k + 1];
      EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), spec.lane_piece_length + 1e-9) << lane.id;
    }
  }
  EXPECT_EQ(passage_lanes, 2 * count_kind(map, AreaKind::kPassage));
}

TEST(GarageTest, IdsAreUniquePerKind) {
  const MapData map = generate_garage(without_grid(GarageSpec{}));
  std::set<std::pair<int, std::string>> seen;
  for (const AreaData& area : map.areas) {
    EXPECT_FALSE(area.id.empty());
    EXPECT_TRUE(seen.insert({static_cast<int>(area.kind), area.id}).second) << area.id;
  }
  std::set<std::string> lanes;
  for (const LaneData& lane : map.lanes) EXPECT_TRUE(lanes.insert(lane.id).second) << lane.id;
  EXPECT_EQ(lanes.count("L1-S2-N"), 1u);
  EXPECT_EQ(lanes.count("C2-S3-W"), 1u);
  EXPECT_EQ(lanes.count("X-2-2-N-E"), 1u);
  EXPECT_EQ(seen.count({static_cast<int>(AreaKind::kPassage), "P-L1-S2"}), 1u);
  EXPECT_EQ(seen.count({static_cast<int>(AreaKind::kIntersection), "X-4-3"}), 1u);
  EXPECT_EQ(seen.count({static_cast<int>(AreaKind::kObstacle), "O-WALL"}), 1u);
}

TEST(GarageTest, WallIsOnePolygonWithAHole) {
  const GarageSpec spec;
  const MapData map = generate_garage(without_grid(spec));
  const auto wall = std::find_if(map.areas.begin(), map.areas.end(),
                                 [](const AreaData& a) { return a.id == "O-WALL"; });
  ASSERT_NE(wall, map.areas.end());
  ASSERT_EQ(wall->polygons.size(), 1u);
  ASSERT_EQ(wall->polygons[0].holes.size(), 1u);
  EXPECT_EQ(locate({spec.width / 2, spec.wall_thickness / 2}, *wall), Where::kInside);
  EXPECT_EQ(locate({spec.width / 2, spec.length / 2}, *wall), Where::kOutside);
}

TEST(GarageTest, EveryLaneEndHasASuccessorAndEveryStartAPredecessor) {
  expect_connected(generate_garage(without_grid(GarageSpec{})));
}

TEST(GarageTest, TurnsStartAndEndOnTheirPassageLanes) {
  const MapData map = generate_garage(without_grid(GarageSpec{}));
  std::map<std::pair<double, double>, const LaneData*> ends, starts;  // passage lanes
  for (const LaneData& lane : map.lanes) {
    if (intersection_lane(lane)) continue;
    ends[{lane.points.back().x, lane.points.back().y}] = &lane;
    starts[{lane.points.front().x, lane.points.front().y}] = &lane;
  }
  const double tolerance = 10.0 * kPi / 180.0;
  for (const LaneData& lane : map.lanes) {
    if (!intersection_lane(lane)) continue;
    const auto in = ends.find({lane.points.front().x, lane.points.front().y});
    const auto out = starts.find({lane.points.back().x, lane.points.back().y});
    ASSERT_NE(in, ends.end()) << lane.id << " does not start where a passage lane ends";
    ASSERT_NE(out, starts.end()) << lane.id << " does not end where a passage lane starts";
    const auto& p = lane.points;
    const auto& a = in->second->points;
    const auto& b = out->second->points;
    EXPECT_LT(angle_between(heading(p[0], p[1]), heading(a[a.size() - 2], a.back())), tolerance)
        << lane.id;
    EXPECT_LT(angle_between(heading(p[p.size() - 2], p.back()), heading(b[0], b[1])), tolerance)
        << lane.id;
    if (lane.id.back() != lane.id[lane.id.size() - 3]) {
      EXPECT_GE(p.size(), 7u) << lane.id << ": a turn has at least 6 pieces";
    }
    // Wholly inside its own intersection square.
    const std::string x = lane.id.substr(0, lane.id.size() - 4);
    const auto area = std::find_if(map.areas.begin(), map.areas.end(), [&](const AreaData& c) {
      return c.kind == AreaKind::kIntersection && c.id == x;
    });
    ASSERT_NE(area, map.areas.end()) << x;
    for (const Point2& q : p) EXPECT_NE(locate(q, *area), Where::kOutside) << lane.id;
  }
}

TEST(GarageTest, LaneVerticesLieInPassableAreas) {
  expect_vertices_in_areas(generate_garage(without_grid(GarageSpec{})));
}

TEST(GarageTest, LanesKeepClearOfObstacles) {
  expect_lanes_clear(generate_garage(without_grid(GarageSpec{})));
}

TEST(GarageTest, AreasTileTheInsideOfTheWalls) {
  const GarageSpec spec;
  expect_tiling(generate_garage(without_grid(spec)), spec, 0.25);
}

TEST(GarageTest, OccupancyMatchesTheSemanticMap) {
  const GarageSpec spec;
  const MapData map = generate_garage(spec);
  ASSERT_TRUE(map.occupancy.has_value());
  const OccupancyData& occ = *map.occupancy;
  EXPECT_EQ(occ.frame.width, static_cast<int>(std::lround(spec.width / spec.occupancy_resolution)));
  EXPECT_EQ(occ.frame.height,
            static_cast<int>(std::lround(spec.length / spec.occupancy_resolution)));
  EXPECT_EQ(occ.frame.resolution, spec.occupancy_resolution);
  EXPECT_EQ(occ.frame.origin, (Point2{0.0, 0.0}));
  ASSERT_EQ(occ.cells.size(), static_cast<std::size_t>(occ.frame.width) * occ.frame.height);
  int checked = 0, free = 0;
  for (int row = 0; row < occ.frame.height; row += 7) {
    for (int col = 0; col < occ.frame.width; col += 5) {
      const Point2 c{(col + 0.5) * occ.frame.resolution, (row + 0.5) * occ.frame.resolution};
      bool in_passable = false, in_obstacle = false, tie = false;
      for (const AreaData& area : map.areas) {
        const Where w = locate(c, area);
        tie = tie || w == Where::kBoundary;
        if (w != Where::kInside) continue;
        (passable(area) ? in_passable : in_obstacle) = true;
      }
      if (tie) continue;
      ++checked;
      const int expected = in_passable && !in_obstacle ? 0 : 100;
      free += expected == 0;
      ASSERT_EQ(occ.at(col, row), expected) << "cell (" << col << ", " << row << ")";
    }
  }
  EXPECT_GT(checked, 100000);
  EXPECT_GT(free, checked / 2);
}

TEST(GarageTest, SeedsVaryTheGarageDeterministically) {
  const MapData regular = generate_garage(without_grid(GarageSpec{}));
  int with_extra_pillars = 0, with_dropped_turns = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    GarageSpec spec = without_grid(GarageSpec{});
    spec.seed = seed;
    const MapData a = generate_garage(spec), b = generate_garage(spec);
    ASSERT_TRUE(same_map(a, b)) << "seed " << seed;
    EXPECT_FALSE(same_map(a, regular)) << "seed " << seed;
    int passage = 0, closed = 0;
    for (const LaneData& lane : a.lanes) {
      if (intersection_lane(lane)) {
        EXPECT_FALSE(lane.closed);
        continue;
      }
      ++passage;
      closed += lane.closed;
    }
    EXPECT_GE(closed, 1) << "seed " << seed;
    EXPECT_LE(closed, std::max(1, passage / 10)) << "seed " << seed;
    with_dropped_turns += a.lanes.size() < regular.lanes.size();
    with_extra_pillars +=
        count_kind(a, AreaKind::kObstacle) > count_kind(regular, AreaKind::kObstacle);
    expect_connected(a);
    expect_lanes_clear(a);
    expect_vertices_in_areas(a);
  }
  EXPECT_GE(with_dropped_turns, 6);
  EXPECT_GE(with_extra_pillars, 6);
}

TEST(GarageTest, ExtraPillarsAreInTheOccupancyGrid) {
  GarageSpec spec;
  spec.seed = 3;
  spec.occupancy_resolution = 0.1;
  const MapData map = generate_garage(spec);
  int extra = 0;
  for (const AreaData& area : map.areas) {
    if (area.id.rfind("O-X-", 0) != 0) continue;
    ++extra;
    const Ring& r = area.polygons[0].outer;
    const Point2 c{(r[0].x + r[2].x) / 2, (r[0].y + r[2].y) / 2};
    const int col = static_cast<int>(c.x / map.occupancy->frame.resolution);
    const int row = static_cast<int>(c.y / map.occupancy->frame.resolution);
    EXPECT_EQ(map.occupancy->at(col, row), 100) << area.id;
    // Inside one parking area.
    const bool in_parking = std::any_of(map.areas.begin(), map.areas.end(), [&](const AreaData& a) {
      return a.kind == AreaKind::kParking && locate(c, a) == Where::kInside;
    });
    EXPECT_TRUE(in_parking) << area.id;
  }
  EXPECT_GE(extra, 1);
}

TEST(GarageTest, OtherSpecsKeepTheInvariants) {
  std::vector<GarageSpec> specs(5);
  specs[0].long_passages = 2;
  specs[0].cross_passages = 2;
  specs[0].width = 40;
  specs[0].length = 40;
  specs[1].long_passages = 6;
  specs[1].cross_passages = 5;
  specs[1].width = 130;
  specs[1].length = 110;
  specs[2].passage_width = 4.0;
  specs[2].lane_offset = 1.0;
  specs[2].lane_piece_length = 3.3;
  specs[3].pillar_size = 0.0;  // no pillars
  specs[3].width = 61.7;
  specs[4].long_passages = 3;
  specs[4].cross_passages = 7;  // blocks wider than long: rows split across
  specs[4].seed = 99;
  for (const GarageSpec& raw : specs) {
    const GarageSpec spec = without_grid(raw);
    SCOPED_TRACE(::testing::Message() << spec.long_passages << "x" << spec.cross_passages << " in "
                                      << spec.width << " x " << spec.length);
    const MapData map = generate_garage(spec);
    EXPECT_EQ(count_kind(map, AreaKind::kIntersection), spec.long_passages * spec.cross_passages);
    expect_connected(map);
    expect_lanes_clear(map);
    expect_vertices_in_areas(map);
    expect_tiling(map, spec, 0.5);
  }
}

// --- parked cars -----------------------------------------------------------------------

/// The bundled "garage in use" (data/garage_in_use/): 70 % of the stalls taken.
GarageSpec in_use() {
  GarageSpec spec;
  spec.parked_fraction = 0.7;
  return spec;
}

bool is_car(const AreaData& area) { return area.id.rfind("O-CAR-", 0) == 0; }

std::vector<const AreaData*> cars_of(const MapData& map) {
  std::vector<const AreaData*> out;
  for (const AreaData& area : map.areas) {
    if (is_car(area)) out.push_back(&area);
  }
  return out;
}

struct Box {
  double x0, y0, x1, y1;
};

Box box_of(const Ring& ring) {
  Box b{ring[0].x, ring[0].y, ring[0].x, ring[0].y};
  for (const Point2& p : ring) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

/// Distance between a car (a convex ring) and a solid area: the least distance of
/// a car edge to the area (0 when it touches or enters it), or 0 when the area
/// reaches inside the car.
double car_distance(const AreaData& car, const AreaData& area) {
  const Ring& ring = car.polygons[0].outer;
  double best = 1e300;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    best = std::min(best, distance_to_area(ring[j], ring[i], area));
  }
  for (const PolygonData& polygon : area.polygons) {
    for (const Point2& p : polygon.outer) {
      if (locate(p, car) == Where::kInside) return 0.0;
    }
  }
  return best;
}

/// Where the stalls of parking box p, opening towards the passage box q, really end
/// (the coordinate across the row): p's edge away from q, or the face of the
/// deepest non-car obstacle without a hole (a pillar) standing across that edge.
double stall_back(const MapData& map, const Box& p, const Box& q, bool long_x) {
  const bool passage_high = long_x ? q.x0 >= p.x1 : q.y0 >= p.y1;
  double back = long_x ? (passage_high ? p.x0 : p.x1) : (passage_high ? p.y0 : p.y1);
  const double edge = back;
  for (const AreaData& area : map.areas) {
    if (area.kind != AreaKind::kObstacle || is_car(area)) continue;
    if (!area.polygons[0].holes.empty()) continue;  // the walls
    const Box b = box_of(area.polygons[0].outer);
    const double lo = long_x ? b.x0 : b.y0, hi = long_x ? b.x1 : b.y1;
    const bool overlaps = long_x ? b.y0 < p.y1 && b.y1 > p.y0 : b.x0 < p.x1 && b.x1 > p.x0;
    if (!overlaps || !(lo < edge && edge < hi)) continue;
    back = passage_high ? std::max(back, hi) : std::min(back, lo);
  }
  return back;
}

/// Every property a parked car must have, from the MapData alone: a car_width x
/// car_length rectangle inside one parking area (named in its id), its length
/// across the row (perpendicular to the passage it faces), nose-in at the back of
/// its stall (its far end car_margin from the parking area's back edge or from the
/// pillars standing across it), at least car_margin (>= robot_radius) from every
/// passage, intersection, wall and pillar, stall_width - car_width or more from
/// every other car, and clear of the lanes like every obstacle.
void expect_cars_parked_well(const MapData& map, const GarageSpec& spec) {
  ASSERT_GE(spec.car_margin, map.parameters.robot_radius);
  const std::vector<const AreaData*> cars = cars_of(map);
  for (const AreaData* car : cars) {
    SCOPED_TRACE(car->id);
    EXPECT_EQ(car->kind, AreaKind::kObstacle);
    ASSERT_EQ(car->polygons.size(), 1u);
    ASSERT_EQ(car->polygons[0].outer.size(), 4u);
    EXPECT_TRUE(car->polygons[0].holes.empty());
    const Box c = box_of(car->polygons[0].outer);
    const double w = c.x1 - c.x0, h = c.y1 - c.y0;
    const bool long_x = w > h;
    EXPECT_NEAR(long_x ? w : h, spec.car_length, 1e-6);
    EXPECT_NEAR(long_x ? h : w, spec.car_width, 1e-6);
    for (const Point2& p : car->polygons[0].outer) {  // an axis-aligned rectangle
      EXPECT_TRUE((p.x == c.x0 || p.x == c.x1) && (p.y == c.y0 || p.y == c.y1));
    }
    // Inside exactly one parking area, the one its id names.
    const Point2 centre{(c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2};
    int parkings = 0;
    Box parking{};
    for (const AreaData& area : map.areas) {
      if (area.kind != AreaKind::kParking || locate(centre, area) != Where::kInside) continue;
      ++parkings;
      parking = box_of(area.polygons[0].outer);
      EXPECT_EQ(car->id.rfind("O-CAR-" + area.id + "-", 0), 0u) << area.id;
      for (const Point2& p : car->polygons[0].outer) EXPECT_NE(locate(p, area), Where::kOutside);
    }
    EXPECT_EQ(parkings, 1);
    std::vector<std::pair<double, Box>> passages;  // distance, box
    for (const AreaData& area : map.areas) {
      if (&area == car || area.kind == AreaKind::kParking) continue;
      const double d = car_distance(*car, area);
      if (area.kind == AreaKind::kPassage) passages.push_back({d, box_of(area.polygons[0].outer)});
      if (is_car(area)) {
        EXPECT_GE(d, spec.stall_width - spec.car_width - 1e-6) << area.id;
      } else {
        EXPECT_GE(d, spec.car_margin - 1e-6) << area.id;
        EXPECT_GE(d, map.parameters.robot_radius - 1e-6) << area.id;
      }
    }
    // The passage it faces (the nearest straight off one of its short sides) exists:
    // the car stands perpendicular to it.
    const std::pair<double, Box>* faced = nullptr;
    for (const auto& passage : passages) {
      const Box& q = passage.second;
      const bool ahead = long_x ? (q.x1 <= c.x0 || q.x0 >= c.x1) && q.y0 < c.y1 && q.y1 > c.y0
                                : (q.y1 <= c.y0 || q.y0 >= c.y1) && q.x0 < c.x1 && q.x1 > c.x0;
      if (ahead && (faced == nullptr || passage.first < faced->first)) faced = &passage;
    }
    ASSERT_TRUE(faced != nullptr) << "not perpendicular to a passage";
    // Nose-in at the back: the far end (away from the passage) car_margin from the
    // back of the stall, the near end no closer to the passage than car_margin.
    const Box& q = faced->second;
    const bool passage_high = long_x ? q.x0 >= c.x1 : q.y0 >= c.y1;
    const double far_end = long_x ? (passage_high ? c.x0 : c.x1) : (passage_high ? c.y0 : c.y1);
    const double back = stall_back(map, parking, q, long_x);
    EXPECT_NEAR(std::abs(far_end - back), spec.car_margin, 1e-6) << "not at the back of the stall";
    EXPECT_GE(faced->first, spec.car_margin - 1e-6);
  }
  expect_lanes_clear(map);
}

int stall_count(GarageSpec spec) {
  spec.parked_fraction = 1.0;
  spec.occupancy_resolution = 0.0;
  return static_cast<int>(cars_of(generate_garage(spec)).size());
}

TEST(GarageTest, NoParkedCarsIsTheDemoGarageWhateverTheCarFields) {
  GarageSpec spec;
  spec.parked_seed = 12345;
  spec.car_width = 1.7;
  spec.car_length = 4.2;
  spec.stall_width = 2.8;
  spec.car_margin = 0.6;
  const MapData a = generate_garage(spec), b = generate_garage(GarageSpec{});
  EXPECT_TRUE(same_map(a, b));
  EXPECT_EQ(io::semantic_to_geojson(a), io::semantic_to_geojson(b));
  EXPECT_TRUE(cars_of(a).empty());
}

TEST(GarageTest, ParkedCarsTakeSeventyPercentOfTheStalls) {
  const MapData all = generate_garage(without_grid([] {
    GarageSpec s;
    s.parked_fraction = 1.0;
    return s;
  }()));
  const MapData some = generate_garage(without_grid(in_use()));
  const int stalls = static_cast<int>(cars_of(all).size());
  const int cars = static_cast<int>(cars_of(some).size());
  // 12 back-to-back half rows of 19 stalls along the long passages; the 5 m rows
  // along the walls are too shallow for a 4.8 m car 0.4 m off the wall and 0.4 m
  // off the passage.
  EXPECT_EQ(stalls, 228);
  EXPECT_EQ(cars, 160);  // round(0.7 x 228)
  EXPECT_EQ(cars, std::lround(0.7 * stalls));
  // The taken stalls are stalls: same id, same rectangle.
  std::map<std::string, Ring> stall_rings;
  for (const AreaData* car : cars_of(all)) stall_rings[car->id] = car->polygons[0].outer;
  for (const AreaData* car : cars_of(some)) {
    ASSERT_EQ(stall_rings.count(car->id), 1u) << car->id;
    EXPECT_EQ(stall_rings[car->id], car->polygons[0].outer) << car->id;
  }
  // Only obstacles are added, after the pillars, before nothing else.
  EXPECT_EQ(count_kind(some, AreaKind::kObstacle),
            count_kind(generate_garage(without_grid(GarageSpec{})), AreaKind::kObstacle) + cars);
  EXPECT_TRUE(is_car(some.areas.back()));
  EXPECT_EQ(some.name, "garage-parked-70");
  // Every row has cars and free stalls (a robot can reach the back of the row).
  std::map<std::string, int> per_row;
  for (const AreaData* car : cars_of(some)) {
    ++per_row[car->id.substr(0, car->id.rfind('-'))];
  }
  EXPECT_EQ(per_row.size(), 12u);
  for (const auto& [row, n] : per_row) {
    EXPECT_GT(n, 0) << row;
    EXPECT_LT(n, 19) << row;
  }
}

TEST(GarageTest, ParkedCarsKeepTheirStallsAndTheRoadsClear) {
  const GarageSpec spec = in_use();
  const MapData map = generate_garage(without_grid(spec));
  expect_cars_parked_well(map, spec);
  expect_connected(map);
  expect_vertices_in_areas(map);
  expect_tiling(map, spec, 0.25);
  // Nose-in at the back: in every half row K-<col>-<row>-W/-E the far end of each
  // car is car_margin + pillar_size / 2 = 0.8 m from the block midline (the pillar
  // line), so the cars of the two halves leave 1.6 m between their ends.
  std::map<std::string, Box> parkings;
  for (const AreaData& area : map.areas) {
    if (area.kind == AreaKind::kParking) parkings[area.id] = box_of(area.polygons[0].outer);
  }
  for (const AreaData* car : cars_of(map)) {
    const std::string row = car->id.substr(6, car->id.rfind('-') - 6);
    ASSERT_EQ(parkings.count(row), 1u) << car->id;
    const Box& p = parkings[row];
    const Box c = box_of(car->polygons[0].outer);
    const bool west = row.back() == 'W';
    ASSERT_TRUE(west || row.back() == 'E') << car->id;
    const double to_midline = west ? p.x1 - c.x1 : c.x0 - p.x0;
    EXPECT_NEAR(to_midline, spec.car_margin + spec.pillar_size / 2, 1e-6) << car->id;
  }
}

TEST(GarageTest, ParkedCarsAreDeterministicAndSeeded) {
  const MapData a = generate_garage(without_grid(in_use()));
  const MapData b = generate_garage(without_grid(in_use()));
  EXPECT_TRUE(same_map(a, b));
  EXPECT_EQ(io::semantic_to_geojson(a), io::semantic_to_geojson(b));
  GarageSpec other = without_grid(in_use());
  other.parked_seed = 2;
  const MapData c = generate_garage(other);
  EXPECT_EQ(cars_of(c).size(), cars_of(a).size());
  EXPECT_FALSE(same_map(a, c));
  // A fixed draw: the stalls mt19937_64(1) picks must not change with the platform
  // or the standard library (the committed data/garage_in_use/ depends on it).
  std::string row;
  for (const AreaData* car : cars_of(a)) {
    if (car->id.rfind("O-CAR-K-3-3-W-", 0) == 0) row += car->id.substr(14) + " ";
  }
  EXPECT_EQ(row, "1 2 3 4 5 7 11 12 14 15 16 17 19 ");
}

TEST(GarageTest, EveryLaneStaysUsableWithParkedCars) {
  // With the occupancy grid, as the committed files are loaded.
  GarageSpec spec = in_use();
  spec.occupancy_resolution = 0.1;
  const MapData data = generate_garage(spec);
  const auto map = Map::build(data);
  EXPECT_EQ(map->stats().blocked_lanes, 0u);
  EXPECT_EQ(map->stats().closed_lanes, 0u);
  EXPECT_EQ(map->stats().obstacles, 37u + cars_of(data).size());
  for (const io::Diagnostic& d : network_diagnostics(*map)) ADD_FAILURE() << d.format();
  // Each car is occupied in the grid; the margin between car and passage is free.
  const OccupancyData& occ = *data.occupancy;
  auto cell = [&](Point2 p) {
    return occ.at(static_cast<int>(p.x / occ.frame.resolution),
                  static_cast<int>(p.y / occ.frame.resolution));
  };
  for (const AreaData* car : cars_of(data)) {
    const Box c = box_of(car->polygons[0].outer);
    EXPECT_EQ(cell({(c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2}), 100) << car->id;
    const bool long_x = c.x1 - c.x0 > c.y1 - c.y0;
    const double ym = (c.y0 + c.y1) / 2, xm = (c.x0 + c.x1) / 2;
    // Just outside both short ends: one faces the passage, the other the back of the
    // stall (the pillar line, car_margin away).
    const Point2 a = long_x ? Point2{c.x0 - 0.15, ym} : Point2{xm, c.y0 - 0.15};
    const Point2 b = long_x ? Point2{c.x1 + 0.15, ym} : Point2{xm, c.y1 + 0.15};
    EXPECT_EQ(cell(a), 0) << car->id;
    EXPECT_EQ(cell(b), 0) << car->id;
  }
}

TEST(GarageTest, ParkedCarsOnOtherSpecs) {
  std::vector<GarageSpec> specs(5);
  specs[0].long_passages = 2;
  specs[0].cross_passages = 2;
  specs[0].width = 40;
  specs[0].length = 40;
  specs[1].long_passages = 3;
  specs[1].cross_passages = 7;   // blocks wider than long: rows along the cross passages
  specs[1].seed = 99;            // closed lanes, dropped turns, extra pillars
  specs[2].parking_depth = 6.0;  // the wall rows take cars too
  specs[2].width = 77;
  specs[2].length = 130;
  specs[3].seed = 4;
  specs[3].stall_width = 1.9;  // bumper to bumper
  specs[3].car_margin = 0.35;
  specs[4].passage_width = 4.0;
  specs[4].lane_offset = 1.0;
  specs[4].car_length = 5.5;
  specs[4].parked_seed = 77;
  for (GarageSpec spec : specs) {
    spec = without_grid(spec);
    for (double fraction : {0.3, 1.0}) {
      spec.parked_fraction = fraction;
      SCOPED_TRACE(::testing::Message()
                   << spec.long_passages << "x" << spec.cross_passages << " parked " << fraction);
      const MapData map = generate_garage(spec);
      const int stalls = stall_count(spec);
      EXPECT_GT(stalls, 0);
      EXPECT_EQ(static_cast<long>(cars_of(map).size()), std::lround(fraction * stalls));
      expect_cars_parked_well(map, spec);
      expect_connected(map);
      expect_vertices_in_areas(map);
      EXPECT_EQ(Map::build(map)->stats().blocked_lanes, 0u);
    }
  }
  // The wall rows of specs[2] hold cars: some car lies in a row along a wall.
  GarageSpec deep = without_grid(specs[2]);
  deep.parked_fraction = 1.0;
  const MapData map = generate_garage(deep);
  const bool wall_row = std::any_of(map.areas.begin(), map.areas.end(), [&](const AreaData& a) {
    return is_car(a) && box_of(a.polygons[0].outer).y0 < deep.wall_thickness + deep.parking_depth;
  });
  EXPECT_TRUE(wall_row);
}

void expect_usage_error(const GarageSpec& spec, const std::string& field) {
  try {
    generate_garage(spec);
    ADD_FAILURE() << "no UsageError for " << field;
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(GarageTest, BadSpecsThrowUsageErrorNamingTheField) {
  GarageSpec s;
  s.long_passages = 1;
  expect_usage_error(s, "long_passages = 1");
  s = GarageSpec{};
  s.cross_passages = 0;
  expect_usage_error(s, "cross_passages = 0");
  s = GarageSpec{};
  s.width = std::nan("");
  expect_usage_error(s, "width = nan");
  s = GarageSpec{};
  s.lane_piece_length = INFINITY;
  expect_usage_error(s, "lane_piece_length = inf");
  s = GarageSpec{};
  s.width = 30;  // four passages and their parking rows do not fit
  expect_usage_error(s, "width = 30");
  s = GarageSpec{};
  s.passage_width = 40;  // passages overlap
  expect_usage_error(s, "GarageSpec.");
  s = GarageSpec{};
  s.lane_offset = 3.0;  // on the passage edge
  expect_usage_error(s, "lane_offset = 3");
  s = GarageSpec{};
  s.length = -5;
  expect_usage_error(s, "length = -5");
  s = GarageSpec{};
  s.pillar_size = -1;
  expect_usage_error(s, "pillar_size = -1");
  s = GarageSpec{};
  s.pillar_spacing = 0.5;
  expect_usage_error(s, "pillar_spacing = 0.5");
  s = GarageSpec{};
  s.wall_thickness = 0;
  expect_usage_error(s, "wall_thickness = 0");
  s = GarageSpec{};
  s.occupancy_resolution = 1e-4;
  expect_usage_error(s, "occupancy_resolution");
  s = GarageSpec{};
  s.parked_fraction = 1.5;
  expect_usage_error(s, "parked_fraction = 1.5");
  s = GarageSpec{};
  s.parked_fraction = -0.1;
  expect_usage_error(s, "parked_fraction = -0.1");
  s = GarageSpec{};
  s.parked_fraction = std::nan("");
  expect_usage_error(s, "parked_fraction = nan");
  s = GarageSpec{};
  s.car_width = 0;
  expect_usage_error(s, "car_width = 0");
  s = GarageSpec{};
  s.car_length = -4.8;
  expect_usage_error(s, "car_length = -4.8");
  s = GarageSpec{};
  s.stall_width = 1.5;  // narrower than a car
  expect_usage_error(s, "stall_width = 1.5");
  s = GarageSpec{};
  s.car_margin = 0.3;  // the inflated car would reach into the passage
  expect_usage_error(s, "car_margin = 0.3");
}

TEST(GarageTest, ManifestParametersAreTheDefaults) {
  const MapData map = generate_garage(without_grid(GarageSpec{}));
  const MapOptions defaults;
  for (const MapParameterSpec& p : map_parameter_specs()) {
    EXPECT_EQ(map.parameters.*p.field, defaults.*p.field) << p.key;
  }
}

// data/garage_in_use/ must always equal what the generator writes now (regenerate
// with the command in data/garage_in_use/README.md), and validate without a warning.
TEST(GarageDataTest, CommittedInUseFilesMatchTheGenerator) {
  namespace fs = std::filesystem;
  test::TempDir dir("in_use");
  io::write_map(generate_garage(in_use()), dir.root().string(), "garage_in_use");
  const fs::path data = fs::path(LANEPLAN_SOURCE_DIR) / "data" / "garage_in_use";
  auto slurp = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  };
  for (const char* name : {"garage_in_use.yaml", "garage_in_use.geojson",
                           "garage_in_use_occupancy.yaml", "garage_in_use_occupancy.pgm"}) {
    ASSERT_TRUE(fs::exists(data / name)) << (data / name);
    EXPECT_TRUE(slurp(data / name) == slurp(dir.root() / name))
        << (data / name) << " is stale: regenerate it (see data/garage_in_use/README.md)";
  }
  for (const io::Diagnostic& d : validate_map((data / "garage_in_use.yaml").string())) {
    ADD_FAILURE() << d.format();
  }
}

}  // namespace
}  // namespace laneplan
