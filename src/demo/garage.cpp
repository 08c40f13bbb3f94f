// The demo-garage generator (laneplan/demo/garage.hpp). The garage is a grid of cells: along x
// the cells alternate gap, long passage, gap, ..., long passage, gap; along y the
// same with the cross passages. A passage x passage cell is an intersection, a
// passage x inner-gap cell a passage segment, everything else parking. Sharing the
// same cell edges (rounded to millimetres once) makes the passable areas tile the
// inside of the walls exactly. Parked cars (GarageSpec::parked_fraction) are
// obstacle rectangles in stalls along the passage side of the parking areas, each
// car nose-in at the back of its stall.
#include "laneplan/demo/garage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "laneplan/error.hpp"
#include "map/lane_buckets.hpp"
#include "map/raster.hpp"

namespace laneplan {
namespace {

using detail::kPi;

/// Lanes keep robot_radius plus this much from every obstacle. Unit: metres.
constexpr double kClearanceMargin = 0.3;
/// Least distance from a lane to its passage edge (the right-turn radius); below
/// it millimetre rounding bends the short arc pieces too much. Unit: metres.
constexpr double kMinTurnRadius = 0.1;
/// Arc pieces of turning lanes: at least this many per quarter circle, so the
/// first and last chords deviate at most 90/(2*6) = 7.5 deg from the passage
/// heading, and none longer than kMaxArcPiece. Unit: metres.
constexpr int kMinArcPieces = 6;
constexpr double kMaxArcPiece = 1.0;
/// Pillars keep at least this much from the end of their parking block. Unit: metres.
constexpr double kPillarEndGap = 0.5;
/// Upper limits that keep the output loadable (the loader refuses |c| > 1e6 m)
/// and the occupancy grid within memory.
constexpr double kMaxSize = 1e5;
constexpr int kMaxPassages = 1000;
constexpr double kMinPieceLength = 0.1;
constexpr double kMinResolution = 0.005;
constexpr double kMaxCells = 2e8;
/// Seeded variations: share of passage lanes closed, chance a turning lane is
/// dropped, and how many extra pillars are tried.
constexpr double kClosedShare = 0.05;
constexpr double kDropTurnChance = 0.15;
constexpr int kMaxExtraPillars = 4;
constexpr int kPillarAttempts = 50;

/// Millimetre grid: every coordinate the generator writes is rounded to it, so
/// the GeoJSON stays short and shared edges are bit-identical.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }
Point2 mm(Point2 p) { return {mm(p.x), mm(p.y)}; }

// --- spec checks -------------------------------------------------------------------

[[noreturn]] void bad_spec(const std::string& field, double value, const std::string& why) {
  std::ostringstream out;
  out << "GarageSpec." << field << " = " << value << ": " << why;
  throw UsageError(out.str());
}

double clearance() { return MapOptions{}.robot_radius + kClearanceMargin; }

void check_finite(const GarageSpec& s) {
  const std::array<std::pair<const char*, double>, 15> fields = {{
      {"width", s.width},
      {"length", s.length},
      {"passage_width", s.passage_width},
      {"lane_offset", s.lane_offset},
      {"parking_depth", s.parking_depth},
      {"wall_thickness", s.wall_thickness},
      {"pillar_size", s.pillar_size},
      {"pillar_spacing", s.pillar_spacing},
      {"lane_piece_length", s.lane_piece_length},
      {"occupancy_resolution", s.occupancy_resolution},
      {"parked_fraction", s.parked_fraction},
      {"car_width", s.car_width},
      {"car_length", s.car_length},
      {"stall_width", s.stall_width},
      {"car_margin", s.car_margin},
  }};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) bad_spec(name, value, "must be finite");
  }
}

/// Gap between neighbouring passages of one family (the two back-to-back
/// parking rows fill it). Unit: metres.
double inner_gap(const GarageSpec& s, double extent, int count) {
  const double span = extent - 2.0 * (s.wall_thickness + s.parking_depth) - s.passage_width;
  return span / (count - 1) - s.passage_width;
}

void check_fit(const GarageSpec& s, const char* extent_name, double extent, const char* count_name,
               int count) {
  if (!(extent > 0.0 && extent <= kMaxSize)) {
    bad_spec(extent_name, extent, "must be in (0, 1e5] m");
  }
  if (count < 2 || count > kMaxPassages) {
    bad_spec(count_name, count, "must be in [2, 1000] (2 or more: no dead ends)");
  }
  const double gap = inner_gap(s, extent, count);
  const double edge = s.passage_width / 2.0 - s.lane_offset;  // lane to passage edge
  // A midline pillar must keep the lanes of both neighbouring passages clear.
  const double need =
      s.pillar_size > 0.0 ? s.pillar_size + 2.0 * std::max(0.0, clearance() - edge) : 0.0;
  if (!(gap > 0.0) || gap < need) {
    std::ostringstream why;
    why << "too small for " << count_name << " = " << count
        << " passages of passage_width = " << s.passage_width
        << " m with parking_depth = " << s.parking_depth
        << " m and wall_thickness = " << s.wall_thickness << " m: the gap between passages is "
        << gap << " m, need more than 0 m and at least " << need << " m";
    bad_spec(extent_name, extent, why.str());
  }
}

void check_spec(const GarageSpec& s) {
  check_finite(s);
  if (!(s.passage_width > 0.0)) bad_spec("passage_width", s.passage_width, "must be > 0 m");
  const double half = s.passage_width / 2.0;
  if (!(s.lane_offset > 0.0 && s.lane_offset <= half - kMinTurnRadius)) {
    std::ostringstream why;
    why << "must be in (0, passage_width/2 - " << kMinTurnRadius << "] = (0, "
        << half - kMinTurnRadius << "] m";
    bad_spec("lane_offset", s.lane_offset, why.str());
  }
  if (!(s.wall_thickness > 0.0)) bad_spec("wall_thickness", s.wall_thickness, "must be > 0 m");
  if (!(s.parking_depth > 0.0)) bad_spec("parking_depth", s.parking_depth, "must be > 0 m");
  if (s.parking_depth + half - s.lane_offset < clearance()) {
    bad_spec("parking_depth", s.parking_depth, "puts the outer lanes too close to the walls");
  }
  if (!(s.pillar_size >= 0.0)) bad_spec("pillar_size", s.pillar_size, "must be >= 0 m");
  if (s.pillar_size > 0.0 && !(s.pillar_spacing > s.pillar_size)) {
    bad_spec("pillar_spacing", s.pillar_spacing, "must be larger than pillar_size");
  }
  if (!(s.lane_piece_length >= kMinPieceLength)) {
    bad_spec("lane_piece_length", s.lane_piece_length, "must be >= 0.1 m");
  }
  if (!(s.parked_fraction >= 0.0 && s.parked_fraction <= 1.0)) {
    bad_spec("parked_fraction", s.parked_fraction, "must be in [0, 1]");
  }
  if (!(s.car_width > 0.0)) bad_spec("car_width", s.car_width, "must be > 0 m");
  if (!(s.car_length > 0.0)) bad_spec("car_length", s.car_length, "must be > 0 m");
  if (!(s.stall_width >= s.car_width)) {
    bad_spec("stall_width", s.stall_width, "must be >= car_width");
  }
  if (!(s.car_margin >= MapOptions{}.robot_radius)) {
    bad_spec("car_margin", s.car_margin,
             "must be >= robot_radius 0.35 m, or inflated cars reach into the passages");
  }
  check_fit(s, "width", s.width, "long_passages", s.long_passages);
  check_fit(s, "length", s.length, "cross_passages", s.cross_passages);
  if (s.occupancy_resolution > 0.0) {
    if (s.occupancy_resolution < kMinResolution) {
      bad_spec("occupancy_resolution", s.occupancy_resolution, "must be >= 0.005 m (or <= 0)");
    }
    const double cells =
        std::ceil(s.width / s.occupancy_resolution) * std::ceil(s.length / s.occupancy_resolution);
    if (cells > kMaxCells) {
      bad_spec("occupancy_resolution", s.occupancy_resolution,
               "makes more than 2e8 occupancy cells");
    }
  }
}

// --- layout --------------------------------------------------------------------------

/// Centre lines of one passage family: the outer ones leave a parking row of
/// parking_depth to the wall, the inner ones are spread evenly.
std::vector<double> passage_centres(const GarageSpec& s, double extent, int count) {
  const double first = s.wall_thickness + s.parking_depth + s.passage_width / 2.0;
  const double last = extent - first;
  std::vector<double> centres;
  centres.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) centres.push_back(mm(first + (last - first) * i / (count - 1)));
  return centres;
}

/// Cell edges along one axis: wall, then both edges of every passage, then wall.
/// Cell k spans [edges[k], edges[k+1]]; odd k are passages, even k gaps.
std::vector<double> cell_edges(const GarageSpec& s, double extent,
                               const std::vector<double>& centres) {
  const double half = s.passage_width / 2.0;
  std::vector<double> edges = {mm(s.wall_thickness)};
  for (double c : centres) {
    edges.push_back(mm(c - half));
    edges.push_back(mm(c + half));
  }
  edges.push_back(mm(extent - s.wall_thickness));
  return edges;
}

enum Dir { kNorth = 0, kEast = 1, kSouth = 2, kWest = 3 };
constexpr std::array<char, 4> kDirName = {'N', 'E', 'S', 'W'};
constexpr std::array<Point2, 4> kDirVec = {{{0, 1}, {1, 0}, {0, -1}, {-1, 0}}};

Dir right_of(Dir d) { return static_cast<Dir>((d + 1) % 4); }
Dir left_of(Dir d) { return static_cast<Dir>((d + 3) % 4); }
Dir opposite(Dir d) { return static_cast<Dir>((d + 2) % 4); }

struct Layout {
  GarageSpec spec;
  std::vector<double> long_x;   ///< centre lines of the long passages, west to east
  std::vector<double> cross_y;  ///< centre lines of the cross passages, south to north
  std::vector<double> edge_x;   ///< cell edges along x
  std::vector<double> edge_y;   ///< cell edges along y
  double half = 0.0;            ///< half the passage width
  double offset = 0.0;          ///< lane offset from the centre line

  Point2 centre(int i, int j) const { return {long_x[i], cross_y[j]}; }

  /// Does intersection (i, j) have an arm on side d?
  bool has_arm(int i, int j, Dir d) const {
    switch (d) {
      case kNorth:
        return j + 1 < static_cast<int>(cross_y.size());
      case kSouth:
        return j > 0;
      case kEast:
        return i + 1 < static_cast<int>(long_x.size());
      case kWest:
        return i > 0;
    }
    return false;
  }

  /// Where the lane travelling in d enters intersection (i, j): on the boundary of
  /// the arm behind it, on the right-hand side (right-hand traffic).
  Point2 entry(int i, int j, Dir d) const {
    const Point2 c = centre(i, j), v = kDirVec[d], r = kDirVec[right_of(d)];
    return mm(Point2{c.x - half * v.x + offset * r.x, c.y - half * v.y + offset * r.y});
  }
  /// Where the lane travelling in d leaves intersection (i, j).
  Point2 exit(int i, int j, Dir d) const {
    const Point2 c = centre(i, j), v = kDirVec[d], r = kDirVec[right_of(d)];
    return mm(Point2{c.x + half * v.x + offset * r.x, c.y + half * v.y + offset * r.y});
  }
};

Layout make_layout(const GarageSpec& s) {
  Layout l;
  l.spec = s;
  l.long_x = passage_centres(s, s.width, s.long_passages);
  l.cross_y = passage_centres(s, s.length, s.cross_passages);
  l.edge_x = cell_edges(s, s.width, l.long_x);
  l.edge_y = cell_edges(s, s.length, l.cross_y);
  l.half = s.passage_width / 2.0;
  l.offset = s.lane_offset;
  return l;
}

// --- areas ---------------------------------------------------------------------------

/// Counter-clockwise rectangle (GeoJSON's outer-ring orientation).
Ring rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

void add_area(MapData& map, AreaKind kind, std::string id, Ring outer,
              std::vector<Ring> holes = {}) {
  AreaData area;
  area.kind = kind;
  area.id = std::move(id);
  area.polygons.push_back(PolygonData{std::move(outer), std::move(holes)});
  map.areas.push_back(std::move(area));
}

std::string num(int one_based) { return std::to_string(one_based); }

void add_passages(const Layout& l, MapData& map) {
  const int n = static_cast<int>(l.long_x.size()), m = static_cast<int>(l.cross_y.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j + 1 < m; ++j) {
      add_area(
          map, AreaKind::kPassage, "P-L" + num(i + 1) + "-S" + num(j + 1),
          rect(l.edge_x[2 * i + 1], l.edge_y[2 * j + 2], l.edge_x[2 * i + 2], l.edge_y[2 * j + 3]));
    }
  }
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      add_area(
          map, AreaKind::kPassage, "P-C" + num(j + 1) + "-S" + num(i + 1),
          rect(l.edge_x[2 * i + 2], l.edge_y[2 * j + 1], l.edge_x[2 * i + 3], l.edge_y[2 * j + 2]));
    }
  }
}

void add_intersections(const Layout& l, MapData& map) {
  for (std::size_t j = 0; j < l.cross_y.size(); ++j) {
    for (std::size_t i = 0; i < l.long_x.size(); ++i) {
      add_area(
          map, AreaKind::kIntersection, "X-" + num(i + 1) + "-" + num(j + 1),
          rect(l.edge_x[2 * i + 1], l.edge_y[2 * j + 1], l.edge_x[2 * i + 2], l.edge_y[2 * j + 2]));
    }
  }
}

/// A gap cell between two passages of the same family (not next to a wall).
bool inner_gap_cell(int k, std::size_t edge_count) {
  return k % 2 == 0 && k > 0 && k + 2 < static_cast<int>(edge_count);
}

/// Parking: every cell that is neither an intersection nor a passage segment. A
/// cell between passages on both axes holds two back-to-back rows, split by the
/// midline along its longer side; pillars stand on that midline.
void add_parking(const Layout& l, MapData& map) {
  const int cols = static_cast<int>(l.edge_x.size()) - 1;
  const int rows = static_cast<int>(l.edge_y.size()) - 1;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const bool pass_c = c % 2 == 1, pass_r = r % 2 == 1;
      const bool inner_c = inner_gap_cell(c, l.edge_x.size());
      const bool inner_r = inner_gap_cell(r, l.edge_y.size());
      if ((pass_c && pass_r) || (pass_c && inner_r) || (pass_r && inner_c)) continue;
      const double x0 = l.edge_x[c], x1 = l.edge_x[c + 1], y0 = l.edge_y[r], y1 = l.edge_y[r + 1];
      const std::string id = "K-" + num(c + 1) + "-" + num(r + 1);
      if (!(inner_c && inner_r)) {
        add_area(map, AreaKind::kParking, id, rect(x0, y0, x1, y1));
      } else if (y1 - y0 >= x1 - x0) {
        const double xm = mm((x0 + x1) / 2.0);
        add_area(map, AreaKind::kParking, id + "-W", rect(x0, y0, xm, y1));
        add_area(map, AreaKind::kParking, id + "-E", rect(xm, y0, x1, y1));
      } else {
        const double ym = mm((y0 + y1) / 2.0);
        add_area(map, AreaKind::kParking, id + "-S", rect(x0, y0, x1, ym));
        add_area(map, AreaKind::kParking, id + "-N", rect(x0, ym, x1, y1));
      }
    }
  }
}

Ring pillar_ring(Point2 centre, double size) {
  const double h = size / 2.0;
  return rect(mm(centre.x - h), mm(centre.y - h), mm(centre.x + h), mm(centre.y + h));
}

/// Pillars every pillar_spacing, centred along the midline of a back-to-back block
/// that runs from lo to hi; none when the block is too short.
std::vector<double> pillar_positions(const GarageSpec& s, double lo, double hi) {
  const double end_gap =
      std::max(kPillarEndGap, clearance() - (s.passage_width / 2.0 - s.lane_offset));
  const double usable = hi - lo - 2.0 * end_gap - s.pillar_size;
  std::vector<double> out;
  if (usable < 0.0) return out;
  const int count = static_cast<int>(std::floor(usable / s.pillar_spacing)) + 1;
  const double first = (lo + hi) / 2.0 - (count - 1) * s.pillar_spacing / 2.0;
  for (int k = 0; k < count; ++k) out.push_back(first + k * s.pillar_spacing);
  return out;
}

void add_obstacles(const Layout& l, MapData& map) {
  const GarageSpec& s = l.spec;
  // The outer walls: one polygon with a clockwise hole (exercises holes).
  Ring hole = rect(l.edge_x.front(), l.edge_y.front(), l.edge_x.back(), l.edge_y.back());
  std::reverse(hole.begin(), hole.end());
  add_area(map, AreaKind::kObstacle, "O-WALL", rect(0.0, 0.0, mm(s.width), mm(s.length)),
           {std::move(hole)});
  if (s.pillar_size <= 0.0) return;
  for (std::size_t r = 0; r + 1 < l.edge_y.size(); ++r) {
    for (std::size_t c = 0; c + 1 < l.edge_x.size(); ++c) {
      if (!inner_gap_cell(static_cast<int>(c), l.edge_x.size()) ||
          !inner_gap_cell(static_cast<int>(r), l.edge_y.size())) {
        continue;
      }
      const double x0 = l.edge_x[c], x1 = l.edge_x[c + 1], y0 = l.edge_y[r], y1 = l.edge_y[r + 1];
      const bool along_y = y1 - y0 >= x1 - x0;  // same split as add_parking
      const std::vector<double> at =
          along_y ? pillar_positions(s, y0, y1) : pillar_positions(s, x0, x1);
      const std::string prefix = "O-P-" + num(c + 1) + "-" + num(r + 1) + "-";
      for (std::size_t k = 0; k < at.size(); ++k) {
        const Point2 centre =
            along_y ? Point2{mm((x0 + x1) / 2.0), at[k]} : Point2{at[k], mm((y0 + y1) / 2.0)};
        add_area(map, AreaKind::kObstacle, prefix + num(k + 1), pillar_ring(centre, s.pillar_size));
      }
    }
  }
}

// --- lanes ---------------------------------------------------------------------------

LaneData straight_lane(std::string id, Point2 from, Point2 to, int pieces) {
  LaneData lane;
  lane.id = std::move(id);
  lane.points.push_back(from);
  for (int k = 1; k < pieces; ++k) {
    const double t = static_cast<double>(k) / pieces;
    lane.points.push_back(mm(Point2{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)}));
  }
  lane.points.push_back(to);
  return lane;
}

int passage_pieces(const GarageSpec& s, Point2 from, Point2 to) {
  const double len = detail::distance(from, to);
  return std::max(1, static_cast<int>(std::ceil(len / s.lane_piece_length - 1e-9)));
}

/// One lane feature per direction per passage segment, from the boundary of one
/// intersection to the boundary of the next.
void add_passage_lanes(const Layout& l, MapData& map) {
  const int n = static_cast<int>(l.long_x.size()), m = static_cast<int>(l.cross_y.size());
  auto add = [&](const std::string& id, Point2 from, Point2 to) {
    map.lanes.push_back(straight_lane(id, from, to, passage_pieces(l.spec, from, to)));
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j + 1 < m; ++j) {
      const std::string base = "L" + num(i + 1) + "-S" + num(j + 1) + "-";
      add(base + "N", l.exit(i, j, kNorth), l.entry(i, j + 1, kNorth));
      add(base + "S", l.exit(i, j + 1, kSouth), l.entry(i, j, kSouth));
    }
  }
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::string base = "C" + num(j + 1) + "-S" + num(i + 1) + "-";
      add(base + "E", l.exit(i, j, kEast), l.entry(i + 1, j, kEast));
      add(base + "W", l.exit(i + 1, j, kWest), l.entry(i, j, kWest));
    }
  }
}

/// A quarter circle about `pivot` (an intersection corner) from `from` to `to`;
/// sweep is +pi/2 for a left (counter-clockwise) turn, -pi/2 for a right one.
LaneData turn_lane(std::string id, Point2 pivot, Point2 from, Point2 to, double sweep) {
  const double radius = std::hypot(from.x - pivot.x, from.y - pivot.y);
  const double a0 = std::atan2(from.y - pivot.y, from.x - pivot.x);
  const int pieces = std::max(
      kMinArcPieces, static_cast<int>(std::ceil(radius * std::abs(sweep) / kMaxArcPiece - 1e-9)));
  LaneData lane;
  lane.id = std::move(id);
  lane.points.push_back(from);  // exactly the entry lane's end
  for (int k = 1; k < pieces; ++k) {
    const double a = a0 + sweep * k / pieces;
    lane.points.push_back(
        mm(Point2{pivot.x + radius * std::cos(a), pivot.y + radius * std::sin(a)}));
  }
  lane.points.push_back(to);  // exactly the exit lane's start
  return lane;
}

/// Intersection (i, j): for every arm a lane enters by and every other arm it can
/// leave by (no U-turns), a through or turning lane.
void add_intersection_lanes(const Layout& l, int i, int j, MapData& map) {
  const Point2 c = l.centre(i, j);
  for (Dir in : {kNorth, kEast, kSouth, kWest}) {
    if (!l.has_arm(i, j, opposite(in))) continue;
    for (Dir out : {kNorth, kEast, kSouth, kWest}) {
      if (out == opposite(in) || !l.has_arm(i, j, out)) continue;
      const std::string id =
          "X-" + num(i + 1) + "-" + num(j + 1) + "-" + kDirName[in] + "-" + kDirName[out];
      const Point2 from = l.entry(i, j, in), to = l.exit(i, j, out);
      if (out == in) {
        map.lanes.push_back(straight_lane(id, from, to, 1));
        continue;
      }
      // The turn pivots about the corner behind the entry on the turning side.
      const bool right = out == right_of(in);
      const Point2 v = kDirVec[in], side = kDirVec[right ? right_of(in) : left_of(in)];
      const Point2 pivot =
          mm(Point2{c.x - l.half * v.x + l.half * side.x, c.y - l.half * v.y + l.half * side.y});
      map.lanes.push_back(turn_lane(id, pivot, from, to, right ? -kPi / 2.0 : kPi / 2.0));
    }
  }
}

void add_lanes(const Layout& l, MapData& map) {
  add_passage_lanes(l, map);
  for (std::size_t j = 0; j < l.cross_y.size(); ++j) {
    for (std::size_t i = 0; i < l.long_x.size(); ++i) {
      add_intersection_lanes(l, static_cast<int>(i), static_cast<int>(j), map);
    }
  }
}

// --- seeded variations ---------------------------------------------------------------

/// Portable draws: the std distributions differ between standard libraries, the
/// raw mt19937_64 sequence does not.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
std::size_t below(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>(uniform01(rng) * n);
}

// The ids say what a lane is: "X-i-j-<in>-<out>" inside intersections, a turn
// when the two directions differ.
bool is_intersection_lane(const LaneData& lane) { return lane.id.rfind("X-", 0) == 0; }
bool is_turn(const LaneData& lane) {
  const std::size_t n = lane.id.size();
  return is_intersection_lane(lane) && lane.id[n - 1] != lane.id[n - 3];
}

void close_some_passage_lanes(std::mt19937_64& rng, MapData& map) {
  std::vector<std::size_t> passage;
  for (std::size_t k = 0; k < map.lanes.size(); ++k) {
    if (!is_intersection_lane(map.lanes[k])) passage.push_back(k);
  }
  const std::size_t count = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(kClosedShare * passage.size())));
  for (std::size_t c = 0; c < count && c < passage.size(); ++c) {
    // Partial Fisher-Yates: each closed lane is drawn from those still open.
    std::swap(passage[c], passage[c + below(rng, passage.size() - c)]);
    map.lanes[passage[c]].closed = true;
  }
}

/// Drops turning lanes, but never the last lane out of an entry or into an exit,
/// so every lane end keeps a successor and every start a predecessor.
void drop_some_turns(std::mt19937_64& rng, MapData& map) {
  // Entry and exit points are bit-identical between the lanes that share them.
  using Key = std::pair<double, double>;
  auto key = [](const Point2& p) { return Key(p.x, p.y); };
  std::map<Key, int> outs, ins;  // intersection lanes leaving an entry / reaching an exit
  for (const LaneData& lane : map.lanes) {
    if (!is_intersection_lane(lane)) continue;
    ++outs[key(lane.points.front())];
    ++ins[key(lane.points.back())];
  }
  std::vector<LaneData> kept;
  for (LaneData& lane : map.lanes) {
    if (is_turn(lane) && uniform01(rng) < kDropTurnChance) {
      int& out = outs[key(lane.points.front())];
      int& in = ins[key(lane.points.back())];
      if (out > 1 && in > 1) {
        --out;
        --in;
        continue;
      }
    }
    kept.push_back(std::move(lane));
  }
  map.lanes = std::move(kept);
}

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// A random extra pillar fits when it lies inside one parking rectangle, keeps
/// clearance from every lane (centre distance minus half diagonal, conservative)
/// and does not touch another obstacle.
bool extra_pillar_fits(const MapData& map, const Ring& pillar, const Ring& parking) {
  const double x0 = pillar[0].x, y0 = pillar[0].y, x1 = pillar[2].x, y1 = pillar[2].y;
  if (x0 < parking[0].x || y0 < parking[0].y || x1 > parking[2].x || y1 > parking[2].y) {
    return false;
  }
  const Point2 c{(x0 + x1) / 2.0, (y0 + y1) / 2.0};
  const double reach = std::hypot(x1 - x0, y1 - y0) / 2.0 + clearance();
  for (const LaneData& lane : map.lanes) {
    for (std::size_t k = 0; k + 1 < lane.points.size(); ++k) {
      if (segment_distance(c, lane.points[k], lane.points[k + 1]) < reach) return false;
    }
  }
  for (const AreaData& area : map.areas) {
    if (area.kind != AreaKind::kObstacle || area.id == "O-WALL") continue;
    const Ring& o = area.polygons[0].outer;
    const double gap = std::max(x1 - x0, 0.5);
    if (x0 < o[2].x + gap && o[0].x < x1 + gap && y0 < o[2].y + gap && o[0].y < y1 + gap) {
      return false;
    }
  }
  return true;
}

void add_extra_pillars(std::mt19937_64& rng, const GarageSpec& s, MapData& map) {
  if (s.pillar_size <= 0.0) return;
  std::vector<std::size_t> parking;
  for (std::size_t k = 0; k < map.areas.size(); ++k) {
    if (map.areas[k].kind == AreaKind::kParking) parking.push_back(k);
  }
  const int wanted = 1 + static_cast<int>(below(rng, kMaxExtraPillars));
  int placed = 0;
  for (int attempt = 0; attempt < kPillarAttempts && placed < wanted; ++attempt) {
    const Ring box = map.areas[parking[below(rng, parking.size())]].polygons[0].outer;
    const Point2 c{box[0].x + uniform01(rng) * (box[2].x - box[0].x),
                   box[0].y + uniform01(rng) * (box[2].y - box[0].y)};
    Ring pillar = pillar_ring(c, s.pillar_size);
    if (!extra_pillar_fits(map, pillar, box)) continue;
    ++placed;
    add_area(map, AreaKind::kObstacle, "O-X-" + num(placed), std::move(pillar));
  }
}

void apply_variations(const GarageSpec& s, MapData& map) {
  std::mt19937_64 rng(s.seed);
  close_some_passage_lanes(rng, map);
  drop_some_turns(rng, map);
  add_extra_pillars(rng, s, map);
}

// --- parked cars ---------------------------------------------------------------------

/// Uniform in [0, n), n >= 1, from the raw engine output by integer rejection: the
/// 2^64 mod n lowest outputs are redrawn, so every value is equally likely and no
/// floating point or std distribution (which differ between libraries) is involved.
std::uint64_t draw_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t reject_under = (0 - n) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= reject_under) return r % n;
  }
}

/// An axis-aligned box; every area the generator makes is a rect() ring.
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

Box bounding_box(const Ring& ring) {
  Box b{ring[0].x, ring[0].y, ring[0].x, ring[0].y};
  for (const Point2& p : ring) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

bool in_box(const Box& b, Point2 p) {
  return p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1;
}

double orient(Point2 o, Point2 a, Point2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Distance from segment pq to the solid box b: 0 when it touches or enters it.
double box_segment_distance(const Box& b, Point2 p, Point2 q) {
  if (in_box(b, p) || in_box(b, q)) return 0.0;
  const std::array<Point2, 4> c = {{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}};
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Point2 a = c[k], e = c[(k + 1) % 4];
    if (orient(p, q, a) * orient(p, q, e) < 0.0 && orient(a, e, p) * orient(a, e, q) < 0.0) {
      return 0.0;
    }
    best = std::min(
        {best, segment_distance(p, a, e), segment_distance(q, a, e), segment_distance(a, p, q)});
  }
  return best;
}

/// Everything a car must keep clear of, as segments: the edges of passages,
/// intersections and obstacles (car_margin) and the lane pieces (the lanes'
/// clearance()), bucketed so each car looks only at its neighbourhood.
class Keepouts {
 public:
  Keepouts(const GarageSpec& s, const MapData& map) {
    auto add_ring = [&](const Ring& ring, double need) {
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
        add(ring[j], ring[i], need);
    };
    for (const AreaData& area : map.areas) {
      if (area.kind == AreaKind::kParking) continue;
      for (const PolygonData& poly : area.polygons) {
        add_ring(poly.outer, s.car_margin);
        for (const Ring& hole : poly.holes) add_ring(hole, s.car_margin);
      }
    }
    for (const LaneData& lane : map.lanes) {
      for (std::size_t k = 0; k + 1 < lane.points.size(); ++k) {
        add(lane.points[k], lane.points[k + 1], clearance());
      }
    }
    reach_ = std::max(s.car_margin, clearance());
    buckets_ = std::make_unique<detail::LaneBuckets>(segments_, kBucketSize);
  }

  /// Does the car keep every required distance?
  bool clear(const Box& car) const {
    for (std::size_t k :
         buckets_->query(car.x0 - reach_, car.y0 - reach_, car.x1 + reach_, car.y1 + reach_)) {
      const Lane& seg = segments_[k];
      // The tolerance absorbs millimetre rounding (11.7 - 11.3 < 0.4 in doubles).
      if (box_segment_distance(car, seg.start, seg.end) < need_[k] - kTolerance) return false;
    }
    return true;
  }

 private:
  static constexpr double kBucketSize = 4.0;  // metres
  static constexpr double kTolerance = 1e-9;  // metres
  void add(Point2 a, Point2 b, double need) {
    Lane seg;
    seg.start = a;
    seg.end = b;
    segments_.push_back(seg);
    need_.push_back(need);
  }
  std::vector<Lane> segments_;
  std::vector<double> need_;
  double reach_ = 0.0;
  std::unique_ptr<detail::LaneBuckets> buckets_;
};

/// Passages by the coordinate of each of their four edges, to find the passages a
/// parking side faces (shared edges are bit-identical: both come from cell_edges).
struct PassageEdges {
  std::array<std::multimap<double, Box>, 4> by_side;  ///< by Dir: the edge on that side

  explicit PassageEdges(const MapData& map) {
    for (const AreaData& area : map.areas) {
      if (area.kind != AreaKind::kPassage) continue;
      const Box b = bounding_box(area.polygons[0].outer);
      by_side[kNorth].emplace(b.y1, b);
      by_side[kEast].emplace(b.x1, b);
      by_side[kSouth].emplace(b.y0, b);
      by_side[kWest].emplace(b.x0, b);
    }
  }

  /// How long side d of parking box p runs along passages on its other side.
  double facing_length(const Box& p, Dir d) const {
    const bool vertical = d == kEast || d == kWest;  // the side runs along y
    const double at = d == kNorth ? p.y1 : d == kEast ? p.x1 : d == kSouth ? p.y0 : p.x0;
    const auto range = by_side[opposite(d)].equal_range(at);
    double length = 0.0;
    for (auto it = range.first; it != range.second; ++it) {
      const Box& q = it->second;
      const double lo = vertical ? std::max(p.y0, q.y0) : std::max(p.x0, q.x0);
      const double hi = vertical ? std::min(p.y1, q.y1) : std::min(p.x1, q.x1);
      length += std::max(0.0, hi - lo);
    }
    return length;
  }
};

struct Stall {
  std::size_t parking = 0;  ///< index into MapData::areas
  int number = 0;           ///< 1-based from the south or west end of its row
  Box car;
};

/// The real back of a row whose stalls open towards `side`, as the coordinate across
/// the row: the edge of parking box p opposite that side or, where obstacles stand
/// across that edge (the pillars on the midline of two back-to-back rows), their
/// face towards the row, the one reaching deepest into p.
double row_back(const Box& p, Dir side, const std::vector<Box>& posts) {
  const bool along_y = side == kEast || side == kWest;  // the row runs along y
  const bool high_side = side == kNorth || side == kEast;
  double back = along_y ? (high_side ? p.x0 : p.x1) : (high_side ? p.y0 : p.y1);
  const double edge = back;
  for (const Box& b : posts) {
    const double lo = along_y ? b.x0 : b.y0, hi = along_y ? b.x1 : b.y1;
    const bool overlaps = along_y ? b.y0 < p.y1 && b.y1 > p.y0 : b.x0 < p.x1 && b.x1 > p.x0;
    if (!overlaps || !(lo < edge && edge < hi)) continue;
    back = high_side ? std::max(back, hi) : std::min(back, lo);
  }
  return back;
}

/// The stalls of one parking box: side by side along the side that faces passages
/// over the greatest length (ties: the first of N, E, S, W), each car with its
/// length across the row and its far end car_margin from the real back of the row
/// (row_back), the row centred on the side and car_margin from its ends; only the
/// stalls whose car fits and keeps clear.
void add_row(const GarageSpec& s, std::size_t parking, const Box& p, const PassageEdges& edges,
             const std::vector<Box>& posts, const Keepouts& keepouts, std::vector<Stall>& out) {
  Dir side = kNorth;
  double best = 0.0;
  for (Dir d : {kNorth, kEast, kSouth, kWest}) {
    const double length = edges.facing_length(p, d);
    if (length > best) {
      best = length;
      side = d;
    }
  }
  if (best <= 0.0) return;
  const bool along_y = side == kEast || side == kWest;  // the row runs along y
  const double lo = along_y ? p.y0 : p.x0, hi = along_y ? p.y1 : p.x1;
  const double room = hi - lo - 2.0 * s.car_margin - s.car_width;
  if (room < 0.0) return;
  const int count = static_cast<int>(std::floor(room / s.stall_width + 1e-9)) + 1;
  // Across the row: from the back towards the passage. Each coordinate is rounded to
  // the millimetre from one rounded edge, so every car is car_width x car_length and
  // neighbours stall_width - car_width apart (for sizes in whole millimetres).
  const bool high_side = side == kNorth || side == kEast;  // the passage is north or east
  const double back = row_back(p, side, posts);
  const double far = mm(high_side ? back + s.car_margin : back - s.car_margin);
  const double d0 = high_side ? far : mm(far - s.car_length);
  const double d1 = high_side ? mm(far + s.car_length) : far;
  // Along the row: centred on the side.
  const double first = mm((lo + hi) / 2.0 - ((count - 1) * s.stall_width + s.car_width) / 2.0);
  for (int k = 0; k < count; ++k) {
    const double a0 = mm(first + k * s.stall_width), a1 = mm(a0 + s.car_width);
    const Box car = along_y ? Box{d0, a0, d1, a1} : Box{a0, d0, a1, d1};
    if (car.x0 < p.x0 || car.y0 < p.y0 || car.x1 > p.x1 || car.y1 > p.y1) continue;
    if (!keepouts.clear(car)) continue;
    out.push_back(Stall{parking, k + 1, car});
  }
}

std::vector<Stall> stalls(const GarageSpec& s, const MapData& map) {
  const PassageEdges edges(map);
  const Keepouts keepouts(s, map);
  std::vector<Box> posts;  // the obstacles without a hole: pillars (not the walls)
  for (const AreaData& area : map.areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons) {
      if (poly.holes.empty()) posts.push_back(bounding_box(poly.outer));
    }
  }
  std::vector<Stall> out;
  for (std::size_t k = 0; k < map.areas.size(); ++k) {
    if (map.areas[k].kind != AreaKind::kParking) continue;
    add_row(s, k, bounding_box(map.areas[k].polygons[0].outer), edges, posts, keepouts, out);
  }
  return out;
}

/// round(parked_fraction x stalls) cars, the stalls drawn by a partial Fisher-Yates
/// shuffle, added in stall order.
void add_parked_cars(const GarageSpec& s, MapData& map) {
  const std::vector<Stall> all = stalls(s, map);
  const auto taken = static_cast<std::size_t>(std::llround(s.parked_fraction * all.size()));
  std::vector<std::size_t> order(all.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::mt19937_64 rng(s.parked_seed);
  for (std::size_t c = 0; c < taken; ++c) {
    std::swap(order[c], order[c + draw_below(rng, order.size() - c)]);
  }
  order.resize(taken);
  std::sort(order.begin(), order.end());
  for (std::size_t k : order) {
    const Stall& st = all[k];
    std::string id = "O-CAR-" + map.areas[st.parking].id + "-" + num(st.number);
    add_area(map, AreaKind::kObstacle, std::move(id),
             rect(st.car.x0, st.car.y0, st.car.x1, st.car.y1));
  }
}

// --- occupancy -----------------------------------------------------------------------

/// 100 outside the passable areas and inside obstacles, 0 elsewhere, judged at
/// the cell centres by the same rasteriser the static layer uses.
OccupancyData rasterise(const GarageSpec& s, const MapData& map) {
  GridFrame grid;
  grid.resolution = s.occupancy_resolution;
  grid.width = static_cast<int>(std::ceil(s.width / s.occupancy_resolution - 1e-9));
  grid.height = static_cast<int>(std::ceil(s.length / s.occupancy_resolution - 1e-9));
  grid.origin = {0.0, 0.0};
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(grid.width) * grid.height, 100);
  for (const AreaData& area : map.areas) {
    if (area.kind == AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons) detail::fill_polygon(poly, grid, mask, 0);
  }
  for (const AreaData& area : map.areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons) detail::fill_polygon(poly, grid, mask, 100);
  }
  OccupancyData occ;
  occ.frame = grid;
  occ.cells.assign(mask.begin(), mask.end());
  return occ;
}

}  // namespace

MapData generate_garage(const GarageSpec& spec) {
  check_spec(spec);
  const Layout layout = make_layout(spec);
  MapData map;
  map.name = spec.seed == 0 ? "garage" : "garage-seed-" + std::to_string(spec.seed);
  if (spec.parked_fraction > 0.0) {
    map.name += "-parked-" + std::to_string(std::lround(100.0 * spec.parked_fraction));
  }
  map.parameters = MapOptions{};
  add_passages(layout, map);
  add_intersections(layout, map);
  add_parking(layout, map);
  add_obstacles(layout, map);
  add_lanes(layout, map);
  if (spec.seed != 0) apply_variations(spec, map);
  if (spec.parked_fraction > 0.0) add_parked_cars(spec, map);
  // The indices the features get in the GeoJSON: areas first, then lanes.
  long index = 0;
  for (AreaData& area : map.areas) area.feature_index = index++;
  for (LaneData& lane : map.lanes) lane.feature_index = index++;
  if (spec.occupancy_resolution > 0.0) map.occupancy = rasterise(spec, map);
  return map;
}

}  // namespace laneplan
