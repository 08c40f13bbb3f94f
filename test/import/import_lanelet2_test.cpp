// laneplan::import::import_lanelet2: hand-written OSM maps, every error, and the
// Lanelet2 example map against an independent Lanelet2-style routing oracle.
#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <pugixml.hpp>
#include <queue>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/validate.hpp"
#include "temp_dir.hpp"

namespace {

using laneplan::MapData;
using laneplan::Point2;
using laneplan::import::import_lanelet2;
using laneplan::import::import_lanelet2_text;
using laneplan::import::Lanelet2Options;
using laneplan::import::Projector;
using laneplan::io::Diagnostics;
using laneplan::io::Severity;

constexpr double kLat0 = 49.0;
constexpr double kLon0 = 8.4;

Lanelet2Options origin_options() {
  Lanelet2Options options;
  options.origin_lat = kLat0;
  options.origin_lon = kLon0;
  return options;
}

// Builds OSM XML with nodes given in metres east/north of the origin.
class Osm {
 public:
  Osm& node(long id, double x, double y, const std::string& extra = "") {
    double lat = 0;
    double lon = 0;
    double h = 0;
    GeographicLib::LocalCartesian(kLat0, kLon0, 0).Reverse(x, y, 0, lat, lon, h);
    char buffer[200];
    std::snprintf(buffer, sizeof buffer, "<node id='%ld' lat='%.12f' lon='%.12f' %s/>\n", id, lat,
                  lon, extra.c_str());
    body_ += buffer;
    return *this;
  }
  Osm& way(long id, const std::vector<long>& nodes, const std::string& tags = "",
           const std::string& extra = "") {
    body_ += "<way id='" + std::to_string(id) + "' " + extra + ">";
    for (long n : nodes) body_ += "<nd ref='" + std::to_string(n) + "'/>";
    body_ += tags + "</way>\n";
    return *this;
  }
  Osm& lanelet(long id, long left, long right, const std::string& tags = "",
               const std::string& extra = "") {
    body_ += "<relation id='" + std::to_string(id) + "' " + extra + ">" +
             "<member type='way' ref='" + std::to_string(left) + "' role='left'/>" +
             "<member type='way' ref='" + std::to_string(right) + "' role='right'/>" +
             "<tag k='type' v='lanelet'/><tag k='subtype' v='road'/>" + tags + "</relation>\n";
    return *this;
  }
  Osm& raw(const std::string& text) {
    body_ += text;
    return *this;
  }
  std::string str() const {
    return "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='test'>\n" +
           body_ + "</osm>\n";
  }

 private:
  std::string body_;
};

std::string tag(const std::string& k, const std::string& v) {
  return "<tag k='" + k + "' v='" + v + "'/>";
}

// A straight lanelet along x from x0 to x1 (|y| = 1.5) with node ids base+0..3,
// ways base+10 (left), base+11 (right).
void straight(Osm& osm, long base, double x0, double x1, long relation,
              const std::string& tags = "") {
  osm.node(base, x0, 1.5).node(base + 1, x1, 1.5).node(base + 2, x0, -1.5).node(base + 3, x1, -1.5);
  osm.way(base + 10, {base, base + 1}).way(base + 11, {base + 2, base + 3});
  osm.lanelet(relation, base + 10, base + 11, tags);
}

Diagnostics run(const std::string& text, MapData& out, Lanelet2Options options = origin_options()) {
  return import_lanelet2_text(text, "test.osm", options, out);
}

int errors(const Diagnostics& d) {
  return static_cast<int>(std::count_if(
      d.begin(), d.end(), [](const auto& x) { return x.severity == Severity::kError; }));
}

std::string all(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d) s += x.format() + "\n";
  return s;
}

// True when some error names file, element and contains text.
bool has_error(const Diagnostics& d, const std::string& file, const std::string& element,
               const std::string& text) {
  return std::any_of(d.begin(), d.end(), [&](const auto& x) {
    return x.severity == Severity::kError && x.file == file && x.feature_id == element &&
           x.message.find(text) != std::string::npos;
  });
}

bool empty(const MapData& m) { return m.lanes.empty() && m.areas.empty() && m.name.empty(); }

int count_kind(const MapData& m, laneplan::AreaKind kind) {
  return static_cast<int>(
      std::count_if(m.areas.begin(), m.areas.end(), [&](const auto& a) { return a.kind == kind; }));
}

int connections(const MapData& m) {
  int n = 0;
  for (const auto& a : m.lanes) {
    for (const auto& b : m.lanes) n += (&a != &b && a.to == b.from) ? 1 : 0;
  }
  return n;
}

// --- small maps -------------------------------------------------------------------

TEST(ImportLanelet2, TwoLaneletRoad) {
  Osm osm;
  osm.node(1, 0, 1.5)
      .node(2, 10, 1.5)
      .node(3, 20, 1.5)
      .node(4, 0, -1.5)
      .node(5, 10, -1.5)
      .node(6, 20, -1.5);
  osm.way(10, {1, 2}).way(11, {4, 5}).way(12, {2, 3}).way(13, {5, 6});
  osm.lanelet(100, 10, 11).lanelet(101, 12, 13, tag("one_way", "yes"));
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  ASSERT_EQ(errors(d), 0) << all(d);
  EXPECT_EQ(m.name, "test");
  ASSERT_EQ(m.lanes.size(), 2u);
  EXPECT_EQ(m.lanes[0].id, "100");
  EXPECT_EQ(m.lanes[0].from, "n1_4");
  EXPECT_EQ(m.lanes[0].to, "n2_5");
  EXPECT_EQ(m.lanes[1].from, "n2_5");
  EXPECT_EQ(connections(m), 1);
  EXPECT_EQ(m.parameters.connect, laneplan::ConnectMode::kNodes);
  for (const auto& lane : m.lanes) {
    for (const auto& p : lane.points) EXPECT_NEAR(p.y, 0.0, 1e-6);
    EXPECT_LT(lane.points.front().x, lane.points.back().x);
  }
  EXPECT_EQ(count_kind(m, laneplan::AreaKind::kPassage), 1);
  EXPECT_EQ(count_kind(m, laneplan::AreaKind::kIntersection), 0);
  const auto map = laneplan::Map::build(m);
  laneplan::PlannerOptions po;
  po.fallback = false;
  EXPECT_EQ(map->stats().blocked_lanes, 0u);  // the dead ends have caps
  EXPECT_EQ(map->stats().connections, 1u);
  const auto r = laneplan::Planner(map, po).plan({2, 0, 0}, {18, 0, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.cost, 16.0, 1e-3);
}

TEST(ImportLanelet2, BoundsInEitherOrderAreAligned) {
  // Right way stored backwards; and a second lanelet with both ways backwards:
  // Lanelet2 aligns both to run with the left bound on the left.
  Osm osm;
  osm.node(1, 0, 1.5).node(2, 10, 1.5).node(3, 0, -1.5).node(4, 10, -1.5);
  osm.way(10, {1, 2}).way(11, {4, 3});
  osm.lanelet(100, 10, 11);
  osm.node(21, 20, 1.5).node(22, 30, 1.5).node(23, 20, -1.5).node(24, 30, -1.5);
  osm.way(30, {22, 21}).way(31, {24, 23});
  osm.lanelet(200, 30, 31);
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  ASSERT_EQ(errors(d), 0) << all(d);
  ASSERT_EQ(m.lanes.size(), 2u);
  EXPECT_EQ(m.lanes[0].from, "n1_3");
  EXPECT_EQ(m.lanes[0].to, "n2_4");
  EXPECT_EQ(m.lanes[1].from, "n21_23");
  for (const auto& lane : m.lanes) {
    EXPECT_LT(lane.points.front().x, lane.points.back().x) << lane.id;
    for (const auto& p : lane.points) EXPECT_NEAR(p.y, 0.0, 1e-6);
  }
}

TEST(ImportLanelet2, TwoWayLaneletMakesTwoLanes) {
  Osm osm;
  straight(osm, 1, 0, 20, 100, tag("one_way", "no"));
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  ASSERT_EQ(errors(d), 0) << all(d);
  ASSERT_EQ(m.lanes.size(), 2u);
  EXPECT_EQ(m.lanes[1].id, "100-rev");
  EXPECT_EQ(m.lanes[1].from, "n4_2");
  EXPECT_EQ(m.lanes[1].to, "n3_1");
  EXPECT_GT(m.lanes[1].points.front().x, m.lanes[1].points.back().x);
  const auto map = laneplan::Map::build(m);
  laneplan::PlannerOptions po;
  po.fallback = false;
  const auto r = laneplan::Planner(map, po).plan({18, 0, 0}, {2, 0, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.cost, 16.0, 1e-3);
}

TEST(ImportLanelet2, ParticipantAndSubtypeRules) {
  Osm osm;
  straight(osm, 1, 0, 10, 100);                                          // road: yes
  straight(osm, 21, 20, 30, 101, tag("participant:vehicle", "no"));      // override: no
  straight(osm, 41, 40, 50, 102, tag("participant:pedestrian", "yes"));  // other override: no
  straight(osm, 61, 60, 70, 103);                                        // walkway, below
  straight(osm, 81, 80, 90, 104, tag("one_way:vehicle", "no"));          // two-way override
  std::string text = osm.str();
  const std::string walk = "<relation id='103' >";
  text.replace(text.find("v='road'", text.find(walk)), 8, "v='walkway'");
  MapData m;
  const Diagnostics d = run(text, m);
  ASSERT_EQ(errors(d), 0) << all(d);
  std::set<std::string> ids;
  for (const auto& lane : m.lanes) ids.insert(lane.id);
  EXPECT_EQ(ids, (std::set<std::string>{"100", "104", "104-rev"}));
}

TEST(ImportLanelet2, CrossingMakesIntersection) {
  // Road A east along y = 0 and road B north along x = 0, each of three lanelets
  // (-20..-3, -3..3, 3..20) sharing their end nodes; the middle ones cross.
  Osm osm;
  const double s[] = {-20, -3, 3, 20};
  for (int i = 0; i < 4; ++i) {
    osm.node(10 + i, s[i], 1.5).node(20 + i, s[i], -1.5);  // road A left, right
    osm.node(30 + i, -1.5, s[i]).node(40 + i, 1.5, s[i]);  // road B left, right
  }
  for (int i = 0; i < 3; ++i) {
    osm.way(110 + i, {10 + i, 11 + i}).way(120 + i, {20 + i, 21 + i});
    osm.way(130 + i, {30 + i, 31 + i}).way(140 + i, {40 + i, 41 + i});
    osm.lanelet(1000 + i, 110 + i, 120 + i).lanelet(2000 + i, 130 + i, 140 + i);
  }
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  ASSERT_EQ(errors(d), 0) << all(d);
  EXPECT_EQ(m.lanes.size(), 6u);
  EXPECT_EQ(connections(m), 4);
  EXPECT_EQ(count_kind(m, laneplan::AreaKind::kIntersection), 1);
  EXPECT_GE(count_kind(m, laneplan::AreaKind::kPassage), 4);
  const auto map = laneplan::Map::build(m);
  laneplan::PlannerOptions po;
  po.fallback = false;
  const auto r = laneplan::Planner(map, po).plan({-15, 0, 0}, {15, 0, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.cost, 30.0, 0.5);
}

TEST(ImportLanelet2, ParkingKeepoutWallAreas) {
  Osm osm;
  straight(osm, 1, 0, 10, 100);
  // Parking: two outer ways (one stored backwards) around a square, one inner ring.
  osm.node(900, 0, 10).node(901, 10, 10).node(902, 10, 20).node(903, 0, 20);
  osm.node(904, 3, 13).node(905, 6, 13).node(906, 6, 16);
  osm.way(910, {900, 901, 902}).way(911, {900, 903, 902}).way(912, {904, 905, 906, 904});
  osm.raw(
      "<relation id='920'><member type='way' ref='910' role='outer'/>"
      "<member type='way' ref='911' role='outer'/><member type='way' ref='912' role='inner'/>" +
      tag("type", "multipolygon") + tag("subtype", "parking") + "</relation>");
  osm.node(930, 0, -10).node(931, 5, -10).node(932, 5, -15);
  osm.way(933, {930, 931, 932, 930}, tag("type", "keepout"));  // closed keep-out way
  osm.node(940, 0, -20).node(941, 20, -20).way(942, {940, 941}, tag("type", "fence"));
  osm.node(950, 30, 0).node(951, 40, 0).way(952, {950, 951}, tag("type", "curbstone"));  // skipped
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  ASSERT_EQ(errors(d), 0) << all(d);
  ASSERT_EQ(count_kind(m, laneplan::AreaKind::kParking), 1);
  ASSERT_EQ(count_kind(m, laneplan::AreaKind::kObstacle), 2);
  for (const auto& a : m.areas) {
    if (a.kind == laneplan::AreaKind::kParking) {
      ASSERT_EQ(a.polygons.size(), 1u);
      EXPECT_EQ(a.polygons[0].holes.size(), 1u);
    }
    if (a.kind == laneplan::AreaKind::kObstacle) {
      double min_y = 1e9, max_y = -1e9;
      for (const auto& p : a.polygons[0].outer) {
        min_y = std::min(min_y, p.y);
        max_y = std::max(max_y, p.y);
      }
      if (max_y < -19) {
        EXPECT_NEAR(max_y - min_y, 0.2, 1e-6);  // the fence strip
      }
    }
  }
  EXPECT_NO_THROW(laneplan::Map::build(m));
}

TEST(ImportLanelet2, JosmNegativeIdsAndActions) {
  Osm osm;
  osm.node(-1, 0, 1.5, "action='modify'").node(-2, 10, 1.5).node(-3, 0, -1.5).node(-4, 10, -1.5);
  osm.node(-5, 50, 50, "action='delete'").node(-6, 60, 60, "visible='false'");
  osm.node(-1, 5, 5, "action='delete'");  // a deleted duplicate is no duplicate
  osm.way(-10, {-1, -2}).way(-11, {-3, -4});
  osm.way(-12, {-5, -6}, "", "action='delete'");
  osm.lanelet(-100, -10, -11, "", "action='modify'");
  osm.lanelet(-101, -12, -99, "", "action='delete'");  // deleted: its missing way is no error
  osm.lanelet(-102, -12, -99, "", "visible='false'");
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  ASSERT_EQ(errors(d), 0) << all(d);
  ASSERT_EQ(m.lanes.size(), 1u);
  EXPECT_EQ(m.lanes[0].id, "-100");
  EXPECT_EQ(m.lanes[0].from, "n-1_-3");
}

TEST(ImportLanelet2, UtmProjectorSanity) {
  Osm osm;
  osm.node(7, 100, 0);
  straight(osm, 1, 0, 20, 100);
  for (const Projector projector : {Projector::kLocalCartesian, Projector::kUtm}) {
    Lanelet2Options options = origin_options();
    options.projector = projector;
    MapData m;
    const Diagnostics d = run(osm.str(), m, options);
    ASSERT_EQ(errors(d), 0) << all(d);
    ASSERT_EQ(m.lanes.size(), 1u);
    const Point2 end = m.lanes[0].points.back();
    EXPECT_NEAR(end.x, 20.0, projector == Projector::kUtm ? 0.05 : 1e-6) << to_string(projector);
    EXPECT_NEAR(end.y, 0.0, projector == Projector::kUtm ? 0.3 : 1e-6) << to_string(projector);
  }
  EXPECT_STREQ(to_string(Projector::kUtm), "utm");
  EXPECT_STREQ(to_string(Projector::kLocalCartesian), "local_cartesian");
}

TEST(ImportLanelet2, UtmPointHundredMetresEast) {
  // A wall from the origin to 100 m east: its obstacle reaches x = 100 in both.
  Osm osm;
  straight(osm, 1, 0, 20, 100);
  osm.node(50, 0, 10).node(51, 100, 10).way(60, {50, 51}, tag("type", "wall"));
  for (const Projector projector : {Projector::kLocalCartesian, Projector::kUtm}) {
    Lanelet2Options options = origin_options();
    options.projector = projector;
    MapData m;
    const Diagnostics d = run(osm.str(), m, options);
    ASSERT_EQ(errors(d), 0) << all(d);
    double max_x = -1e9;
    for (const auto& a : m.areas) {
      if (a.kind != laneplan::AreaKind::kObstacle) continue;
      for (const auto& p : a.polygons[0].outer) max_x = std::max(max_x, p.x);
    }
    EXPECT_NEAR(max_x, 100.0, 0.3) << to_string(projector);
  }
}

// --- errors -------------------------------------------------------------------------

TEST(ImportLanelet2, ErrorLaneletWithoutBound) {
  Osm osm;
  osm.node(1, 0, 1.5).node(2, 10, 1.5).way(10, {1, 2});
  osm.raw("<relation id='100'><member type='way' ref='10' role='right'/>" + tag("type", "lanelet") +
          "</relation>");
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  EXPECT_TRUE(has_error(d, "test.osm", "relation 100", "lanelet has no left way")) << all(d);
  EXPECT_TRUE(empty(m));
}

TEST(ImportLanelet2, ErrorMissingNodeAndMember) {
  Osm osm;
  straight(osm, 1, 0, 10, 100);
  osm.way(40, {1, 999});
  osm.raw("<relation id='300'><member type='way' ref='77' role='outer'/>" +
          tag("type", "multipolygon") + "</relation>");
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  EXPECT_TRUE(has_error(d, "test.osm", "way 40", "names node 999, which is missing")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "relation 300", "member way 77 (role \"outer\") is missing"))
      << all(d);
  EXPECT_TRUE(empty(m));
}

TEST(ImportLanelet2, ErrorCoordinates) {
  Osm osm;
  straight(osm, 1, 0, 10, 100);
  osm.raw("<node id='50' lat='91' lon='8'/><node id='51' lat='49' lon='abc'/>");
  osm.raw("<node id='52' lat='nan' lon='8'/><node id='53' lon='8'/>");
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  EXPECT_TRUE(has_error(d, "test.osm", "node 50", "lat 91 is out of range")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "node 51", "lon \"abc\" is not a number")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "node 52", "is not a number")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "node 53", "lat is missing")) << all(d);
  EXPECT_TRUE(empty(m));
}

TEST(ImportLanelet2, ErrorOptions) {
  Osm osm;
  straight(osm, 1, 0, 10, 100);
  MapData m;
  Lanelet2Options options;  // no origin
  Diagnostics d = run(osm.str(), m, options);
  EXPECT_TRUE(has_error(d, "test.osm", "options", "origin_lat is not given")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "options", "origin_lon is not given")) << all(d);
  EXPECT_TRUE(empty(m));
  options = origin_options();
  options.origin_lat = 95;
  options.origin_lon = -200;
  d = run(osm.str(), m, options);
  EXPECT_TRUE(has_error(d, "test.osm", "options", "origin_lat 95 is out of range")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "options", "origin_lon -200 is out of range")) << all(d);
  options = origin_options();
  options.participant = "pedestrian";
  d = run(osm.str(), m, options);
  EXPECT_TRUE(has_error(d, "test.osm", "options", "participant \"pedestrian\" is not supported"))
      << all(d);
  EXPECT_TRUE(empty(m));
  options = origin_options();
  options.parameters = {{"robot_radius", "-1"}};
  d = run(osm.str(), m, options);
  EXPECT_EQ(errors(d), 1) << all(d);
  EXPECT_EQ(d.at(0).file, "--param");
  EXPECT_TRUE(empty(m));
  options.parameters = {{"robot_radius", "0.5"}};
  d = run(osm.str(), m, options);
  EXPECT_EQ(errors(d), 0) << all(d);
  EXPECT_DOUBLE_EQ(m.parameters.robot_radius, 0.5);
}

TEST(ImportLanelet2, ErrorDuplicateIds) {
  Osm osm;
  straight(osm, 1, 0, 10, 100);
  osm.node(1, 3, 3).way(11, {1, 2}).lanelet(100, 11, 12);
  MapData m;
  const Diagnostics d = run(osm.str(), m);
  EXPECT_TRUE(has_error(d, "test.osm", "node 1", "duplicate node id 1")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "way 11", "duplicate way id 11")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "relation 100", "duplicate relation id 100")) << all(d);
  EXPECT_TRUE(empty(m));
}

TEST(ImportLanelet2, ErrorMalformedXmlAndUnreadableFile) {
  MapData m;
  Diagnostics d = run("<osm><node id='1' lat='49' lon='8'></osm>", m);
  ASSERT_EQ(errors(d), 1) << all(d);
  EXPECT_NE(d[0].message.find("malformed XML: "), std::string::npos) << all(d);
  EXPECT_NE(d[0].message.find("at byte "), std::string::npos) << all(d);
  EXPECT_EQ(d[0].file, "test.osm");
  EXPECT_TRUE(empty(m));
  d = run("<html/>", m);
  EXPECT_TRUE(has_error(d, "test.osm", "", "no <osm> root element")) << all(d);
  d = run("<osm/>", m);
  EXPECT_TRUE(has_error(d, "test.osm", "", "no lanelet the vehicle may use")) << all(d);
  d =
      run("<osm><node id='x1' lat='49' lon='8'/><relation id='5'><member type='area' ref='1' "
          "role=''/></relation></osm>",
          m);
  EXPECT_TRUE(has_error(d, "test.osm", "node x1", "id \"x1\" is not an integer")) << all(d);
  EXPECT_TRUE(has_error(d, "test.osm", "relation 5", "member type \"area\"")) << all(d);
  d = import_lanelet2("/nonexistent/dir/map.osm", origin_options(), m);
  EXPECT_TRUE(has_error(d, "/nonexistent/dir/map.osm", "", "cannot read file")) << all(d);
  EXPECT_TRUE(empty(m));
  laneplan::test::TempDir dir("lanelet2");
  d = import_lanelet2(dir.root().string(), origin_options(), m);
  EXPECT_TRUE(has_error(d, dir.root().string(), "", "cannot read file")) << all(d);
}

// --- the Lanelet2 example map ----------------------------------------------------------

std::string example_map() {
  for (const char* p : {LANEPLAN_SOURCE_DIR "/data/lanelet2/mapping_example.osm",
                        LANEPLAN_SOURCE_DIR "/../shared/data/lanelet2/mapping_example.osm"}) {
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

// The oracle: Lanelet2's routing over lanelet successors, from the OSM directly.
struct OracleLanelet {
  long long id = 0;
  std::vector<Point2> left, right;
  std::vector<long long> left_ids, right_ids;
  bool two_way = false;
  double length = 0;
};

double poly_length(const std::vector<Point2>& l) {
  double s = 0;
  for (std::size_t i = 1; i < l.size(); ++i)
    s += std::hypot(l[i].x - l[i - 1].x, l[i].y - l[i - 1].y);
  return s;
}

Point2 along(const std::vector<Point2>& l, double t) {  // t: fraction of length
  const double target = t * poly_length(l);
  double s = 0;
  for (std::size_t i = 1; i < l.size(); ++i) {
    const double d = std::hypot(l[i].x - l[i - 1].x, l[i].y - l[i - 1].y);
    if (s + d >= target && d > 0) {
      const double u = (target - s) / d;
      return {l[i - 1].x + u * (l[i].x - l[i - 1].x), l[i - 1].y + u * (l[i].y - l[i - 1].y)};
    }
    s += d;
  }
  return l.back();
}

double side(const std::vector<Point2>& l, Point2 p) {  // Lanelet2 signedDistance sign
  double best = 1e18;
  double sign = 1;
  for (std::size_t i = 1; i < l.size(); ++i) {
    const Point2 a = l[i - 1], b = l[i];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
    t = std::max(0.0, std::min(1.0, t));
    const double d = std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
    if (d < best) {
      best = d;
      sign = dx * (p.y - a.y) - dy * (p.x - a.x) >= 0 ? 1 : -1;
    }
  }
  return sign * best;
}

Point2 mid(const std::vector<Point2>& l) {
  return l.size() > 2 ? l[l.size() / 2]
                      : Point2{(l.front().x + l.back().x) / 2, (l.front().y + l.back().y) / 2};
}

std::vector<OracleLanelet> oracle_lanelets(const std::string& file) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(file.c_str()));
  const GeographicLib::LocalCartesian lc(kLat0, kLon0, 0);
  std::map<long long, Point2> nodes;
  std::map<long long, std::vector<long long>> ways;
  const auto root = doc.child("osm");
  for (auto n : root.children("node")) {
    double x, y, z;
    lc.Forward(n.attribute("lat").as_double(), n.attribute("lon").as_double(), 0, x, y, z);
    nodes[n.attribute("id").as_llong()] = {x, y};
  }
  for (auto w : root.children("way")) {
    auto& ids = ways[w.attribute("id").as_llong()];
    for (auto nd : w.children("nd")) ids.push_back(nd.attribute("ref").as_llong());
  }
  std::vector<OracleLanelet> result;
  for (auto r : root.children("relation")) {
    std::map<std::string, std::string> tags;
    for (auto t : r.children("tag")) tags[t.attribute("k").value()] = t.attribute("v").value();
    if (tags["type"] != "lanelet") continue;
    bool has_participant = false;
    for (const auto& [k, v] : tags) has_participant |= k.rfind("participant", 0) == 0;
    const std::string st = tags["subtype"];
    const bool usable = has_participant ? tags["participant:vehicle"] == "yes"
                                        : (st == "road" || st == "highway" || st == "" ||
                                           st == "play_street" || st == "exit");
    if (!usable) continue;
    OracleLanelet l;
    l.id = r.attribute("id").as_llong();
    for (auto m : r.children("member")) {
      const std::string role = m.attribute("role").value();
      auto& ids = role == "left" ? l.left_ids : l.right_ids;
      if (role != "left" && role != "right") continue;
      ids = ways[m.attribute("ref").as_llong()];
    }
    for (long long id : l.left_ids) l.left.push_back(nodes[id]);
    for (long long id : l.right_ids) l.right.push_back(nodes[id]);
    if (!(side(l.left, mid(l.right)) < 0)) {
      std::reverse(l.left.begin(), l.left.end());
      std::reverse(l.left_ids.begin(), l.left_ids.end());
    }
    if (!(side(l.right, mid(l.left)) > 0)) {
      std::reverse(l.right.begin(), l.right.end());
      std::reverse(l.right_ids.begin(), l.right_ids.end());
    }
    std::vector<Point2> c;
    for (int i = 0; i <= 400; ++i) {
      const Point2 a = along(l.left, i / 400.0), b = along(l.right, i / 400.0);
      c.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
    }
    l.length = poly_length(c);
    const std::string ow = tags.count("one_way") ? tags["one_way"] : "yes";
    l.two_way = ow == "no" || ow == "false" || ow == "0";
    result.push_back(std::move(l));
  }
  return result;
}

TEST(ImportLanelet2, ExampleMap) {
  const std::string file = example_map();
  if (file.empty()) GTEST_SKIP() << "mapping_example.osm not found in data/lanelet2 or ../shared";
  MapData data;
  const auto t0 = std::chrono::steady_clock::now();
  const Diagnostics d = import_lanelet2(file, origin_options(), data);
  const double import_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(errors(d), 0) << all(d);
  std::cout << all(d);
  const std::vector<OracleLanelet> oracle = oracle_lanelets(file);
  int lanelets_read = 0;
  {
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file(file.c_str()));
    for (auto r : doc.child("osm").children("relation")) {
      for (auto t : r.children("tag")) {
        lanelets_read += std::string(t.attribute("k").value()) == "type" &&
                         std::string(t.attribute("v").value()) == "lanelet";
      }
    }
  }
  const int passages = count_kind(data, laneplan::AreaKind::kPassage);
  const int intersections = count_kind(data, laneplan::AreaKind::kIntersection);
  std::cout << "[example] import " << import_ms << " ms, " << d.size() << " warnings, "
            << lanelets_read << " lanelets read, " << oracle.size() << " usable lanelets, "
            << data.lanes.size() << " lanes, " << passages << " passages, " << intersections
            << " intersections, " << count_kind(data, laneplan::AreaKind::kParking) << " parking, "
            << count_kind(data, laneplan::AreaKind::kObstacle) << " obstacles\n";
  RecordProperty("import_ms", std::to_string(import_ms));
  RecordProperty("lanes", std::to_string(data.lanes.size()));
  EXPECT_GT(passages, 0);
  EXPECT_GT(intersections, 0);
  std::size_t expected_lanes = 0;
  for (const auto& l : oracle) expected_lanes += l.two_way ? 2 : 1;
  EXPECT_EQ(data.lanes.size(), expected_lanes);

  // validate_map on the written map.
  laneplan::test::TempDir dir("lanelet2_example");
  laneplan::io::write_map(data, dir.root().string(), "example");
  if (const char* keep = std::getenv("LANEPLAN_KEEP_EXAMPLE")) {
    laneplan::io::write_map(data, keep, "example");  // for looking at it
  }
  const Diagnostics v = laneplan::validate_map(dir.path("example.yaml"));
  std::cout << "[example] validate: " << errors(v) << " errors, " << v.size() - errors(v)
            << " warnings\n";
  EXPECT_EQ(errors(v), 0) << all(v);
  std::map<std::string, int> kinds;  // warnings by their message's first words
  for (const auto& x : v) {
    std::string m = x.message;
    for (const char* what : {"lane ", "area ", "intersection ", "passage "}) {
      if (m.rfind(what, 0) == 0 && m.find(' ', std::strlen(what)) != std::string::npos) {
        m = std::string(what) + "X" + m.substr(m.find(' ', std::strlen(what)));
      }
    }
    kinds[m.substr(0, 60)]++;
    if (m.find("crosses an obstacle") != std::string::npos) {
      std::cout << "[example]   blocked: " << x.message.substr(0, x.message.find(' ', 5)) << "\n";
    }
  }
  for (const auto& [k, n] : kinds) std::cout << "[example]   " << n << " x " << k << "...\n";

  // Oracle: Dijkstra over lanelet directions, edge cost (len(a) + len(b)) / 2.
  std::map<long long, std::size_t> index;
  for (std::size_t i = 0; i < oracle.size(); ++i) index[oracle[i].id] = i;
  struct Dir {
    std::size_t lanelet;
    bool reverse;
    std::pair<long long, long long> start, end;
  };
  std::vector<Dir> dirs;
  for (std::size_t i = 0; i < oracle.size(); ++i) {
    const auto& l = oracle[i];
    dirs.push_back({i,
                    false,
                    {l.left_ids.front(), l.right_ids.front()},
                    {l.left_ids.back(), l.right_ids.back()}});
    if (l.two_way) {
      dirs.push_back({i,
                      true,
                      {l.right_ids.back(), l.left_ids.back()},
                      {l.right_ids.front(), l.left_ids.front()}});
    }
  }
  auto dijkstra = [&](std::size_t from_lanelet) {
    std::vector<double> dist(dirs.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      if (dirs[k].lanelet == from_lanelet) queue.push({dist[k] = 0, k});
    }
    while (!queue.empty()) {
      const auto [c, k] = queue.top();
      queue.pop();
      if (c > dist[k]) continue;
      for (std::size_t j = 0; j < dirs.size(); ++j) {
        if (dirs[j].start != dirs[k].end) continue;
        const double w = (oracle[dirs[k].lanelet].length + oracle[dirs[j].lanelet].length) / 2;
        if (c + w < dist[j]) queue.push({dist[j] = c + w, j});
      }
    }
    std::vector<double> best(oracle.size(), std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      best[dirs[k].lanelet] = std::min(best[dirs[k].lanelet], dist[k]);
    }
    return best;
  };

  // Pairs: every ordered pair of a sample of 12 usable lanelets (every k-th in file
  // order), and, for every 4th usable lanelet, the reachable lanelet farthest from
  // it by the oracle. Start and goal are the centres of the forward lanes.
  std::map<std::string, const laneplan::LaneData*> lanes;
  for (const auto& lane : data.lanes) lanes[lane.id] = &lane;
  std::vector<std::size_t> sample;
  const std::size_t step = std::max<std::size_t>(1, oracle.size() / 12);
  for (std::size_t i = 0; i < oracle.size() && sample.size() < 12; i += step) sample.push_back(i);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const std::size_t a : sample) {
    for (const std::size_t b : sample) {
      if (a != b) pairs.emplace_back(a, b);
    }
  }
  const std::size_t grid_pairs = pairs.size();
  std::map<std::size_t, std::vector<double>> best_from;
  for (std::size_t a = 0; a < oracle.size(); a += 4) {
    const std::vector<double>& best = best_from[a] = dijkstra(a);
    std::size_t far = a;
    for (std::size_t b = 0; b < oracle.size(); ++b) {
      if (std::isfinite(best[b]) && (far == a || best[b] > best[far])) far = b;
    }
    if (far != a) pairs.emplace_back(a, far);
  }
  const auto map = laneplan::Map::build(data);
  laneplan::PlannerOptions po;
  po.fallback = false;
  const laneplan::Planner planner(map, po);
  auto lanelet_of = [&](laneplan::LaneIndex i) {
    return data.lanes[static_cast<std::size_t>(map->lanes()[static_cast<std::size_t>(i)].source)]
        .id;
  };
  int ok = 0, no_path = 0, other = 0, reachable = 0, missed = 0, extra = 0, compared = 0, above = 0,
      savings = 0, equal = 0;
  double max_excess = 0, sum_oracle = 0, sum_plan = 0, max_saving = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [a, b] = pairs[k];
    if (best_from.count(a) == 0) best_from[a] = dijkstra(a);
    const double oracle_cost = best_from[a][b];
    const Point2 pa = along(lanes.at(std::to_string(oracle[a].id))->points, 0.5);
    const Point2 pb = along(lanes.at(std::to_string(oracle[b].id))->points, 0.5);
    const auto r = planner.plan({pa.x, pa.y, 0}, {pb.x, pb.y, 0});
    const bool connected = std::isfinite(oracle_cost);
    reachable += connected;
    ok += r.ok();
    if (r.status == laneplan::PlanStatus::kNoPath) {
      ++no_path;
      EXPECT_FALSE(r.message.empty());
    } else if (!r.ok()) {
      ++other;
      std::cout << "[example] pair " << oracle[a].id << " -> " << oracle[b].id << ": "
                << laneplan::to_string(r.status) << ": " << r.message << "\n";
    }
    if (connected && !r.ok()) {
      ++missed;
      std::cout << "[example] pair " << oracle[a].id << " -> " << oracle[b].id << ": oracle "
                << oracle_cost << " m, planner " << laneplan::to_string(r.status) << ": "
                << r.message << "\n";
    }
    if (!connected && r.ok()) {
      ++extra;  // laneplan joined start or goal to another lanelet's lane (reverse lanes, Psi)
      if (extra <= 5) {
        std::cout << "[example] pair " << oracle[a].id << " -> " << oracle[b].id
                  << ": no lanelet route, planner ok via lanes " << lanelet_of(r.lanes.front())
                  << " ... " << lanelet_of(r.lanes.back()) << ", cost " << r.cost << " ("
                  << laneplan::to_string(r.plan_case) << ")\n";
      }
    }
    if (r.ok() && connected) {
      ++compared;
      sum_oracle += oracle_cost;
      sum_plan += r.cost;
      const double excess = r.cost - oracle_cost;
      max_excess = std::max(max_excess, excess);
      max_saving = std::max(max_saving, -excess);
      equal += std::fabs(excess) <= 0.05;
      if (-excess > 1.0 && ++savings <= 5) {
        std::cout << "[example] pair " << oracle[a].id << " -> " << oracle[b].id << ": cost "
                  << r.cost << " < oracle " << oracle_cost << " ("
                  << laneplan::to_string(r.plan_case) << ", lanes " << lanelet_of(r.lanes.front())
                  << " ... " << lanelet_of(r.lanes.back()) << ", start cut " << r.start_cut.size()
                  << " points, goal cut " << r.goal_cut.size() << ")\n";
      }
      if (excess > 0.05) {
        ++above;
        std::cout << "[example] pair " << oracle[a].id << " -> " << oracle[b].id << ": cost "
                  << r.cost << " > oracle " << oracle_cost << " ("
                  << laneplan::to_string(r.plan_case) << ")\n";
      }
    }
  }
  std::cout << "[example] " << pairs.size() << " pairs (" << grid_pairs
            << " sample x sample): " << ok << " ok, " << no_path << " no_path, " << other
            << " other; the oracle connects " << reachable << ", of them planned "
            << reachable - missed << "; planned without a "
            << "lanelet route " << extra << "; compared " << compared << ", cost sums planner "
            << sum_plan << " / oracle " << sum_oracle << ", max excess " << max_excess
            << " m, max saving " << max_saving << " m, " << equal << " equal within 5 cm, " << above
            << " above the oracle by > 5 cm, " << savings << " below it by > 1 m\n";
  RecordProperty("pairs", std::to_string(pairs.size()));
  EXPECT_GE(pairs.size(), 50u);
  EXPECT_GE(reachable, 50);
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(other, 0);
  EXPECT_EQ(above, 0);
}

}  // namespace
