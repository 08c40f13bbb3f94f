// Tests of the result writers (JSON, GeoJSON, CSV) and the SVG renderer.
// Results are built by hand so that these tests check the writers alone.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "laneplan/error.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/plan_output.hpp"
#include "test_maps.hpp"
#include "test_text.hpp"

namespace laneplan {
namespace {

using test::lane;
using test::occurrences;

using nlohmann::json;

using test::area;
using test::rect;

// A two-lane passage, right-hand traffic:
//
//  y 6 +--------------------------------------+
//      |   B:1 <--------- B:0 <---------      |  B: (18,4.5) -> (10,4.5) -> (2,4.5)
//      |                                      |
//      |   ---------> A:0 ---------> A:1      |  A: (2,1.5) -> (10,1.5) -> (18,1.5)
//    0 +--------------------------------------+
//      0                                     20  x
MapData two_lane_passage(const std::string& lane_a_id = "A") {
  MapData d;
  d.name = "two-lane passage";
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.lanes.push_back(lane(lane_a_id, 1, {{2, 1.5}, {10, 1.5}, {18, 1.5}}));
  d.lanes.push_back(lane("B", 2, {{18, 4.5}, {10, 4.5}, {2, 4.5}}));
  return d;
}

// A path from (3, 1) across to lane A, along it, and off to (16, 1).
PlanResult straight_result() {
  PlanResult r;
  r.status = PlanStatus::kOk;
  r.plan_case = PlanCase::kCase1;
  r.path = {{3, 1, M_PI / 2, kNoLane},
            {3, 1.5, 0, 0},
            {10, 1.5, 0, 1},
            {16, 1.5, 0, 1},
            {16, 1, -M_PI / 2, kNoLane}};
  r.length = 0.5 + 13 + 0.5;
  r.start_cut = {{3, 1}, {3, 1.5}};
  r.goal_cut = {{16, 1.5}, {16, 1}};
  r.lanes = {0, 1};
  PlanLeg leg;
  leg.status = PlanStatus::kOk;
  leg.length = r.length;
  leg.first_point = 0;
  leg.last_point = 4;
  leg.start_cut = r.start_cut;
  leg.goal_cut = r.goal_cut;
  leg.lanes = r.lanes;
  r.legs = {leg};
  r.curvature = {2.5, 0.75};
  return r;
}

RunTimes run_times(double median, double min, double max, int runs) {
  RunTimes t;
  t.runs = runs;
  t.total = {median, min, max};
  return t;
}

std::set<std::string> keys(const json& j) {
  std::set<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) out.insert(it.key());
  return out;
}

// --- JSON -------------------------------------------------------------------------------

TEST(OutputJson, TurnsInPlaceAndWarningsAsTheContractSays) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r = straight_result();
  r.turn_in_place = {0.5, -3.0};
  r.warnings.push_back({{1.25, 2.5}, "start: no free curve"});
  for (const std::string& text : {plan_to_json(*map, r), plan_to_json_line(*map, r, "7")}) {
    const json j = json::parse(text);
    EXPECT_EQ(j["turn_in_place"], json::parse(R"({"start": 0.5, "goal": -3.0})"));
    EXPECT_EQ(j["warnings"],
              json::parse(R"([{"at": [1.25, 2.5], "message": "start: no free curve"}])"));
  }
}

TEST(OutputJson, HasExactlyTheContractKeysAndTypes) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r = straight_result();
  r.metrics = PathMetrics{14.0, 0.1, 0.25, 5};
  const json j = json::parse(plan_to_json(*map, r, run_times(12.5, 10.0, 20.0, 3)));

  EXPECT_EQ(keys(j), (std::set<std::string>{"status", "message", "case", "length", "cost",
                                            "metrics", "time_us", "route", "legs", "curvature",
                                            "turn_in_place", "warnings", "path"}));
  EXPECT_EQ(j["turn_in_place"], json::parse(R"({"start": 0.0, "goal": 0.0})"));
  EXPECT_TRUE(j["warnings"].is_array() && j["warnings"].empty());
  // Every part driven, in order: the cuts, and the lanes by feature id and piece.
  EXPECT_EQ(j["route"], json::parse(R"([{"off_lane": "start_access", "length": 0.5},
                                        {"lane": "A", "piece": 0, "length": 7.0},
                                        {"lane": "A", "piece": 1, "length": 6.0},
                                        {"off_lane": "goal_access", "length": 0.5}])"));
  ASSERT_EQ(j["legs"].size(), 1u);
  EXPECT_EQ(keys(j["legs"][0]),
            (std::set<std::string>{"status", "message", "case", "length", "cost", "first_point",
                                   "last_point", "route"}));
  EXPECT_EQ(j["legs"][0]["last_point"], 4);
  EXPECT_EQ(j["legs"][0]["route"], j["route"]);
  EXPECT_EQ(j["curvature"], json::parse(R"({"max": 2.5, "rms": 0.75})"));
  EXPECT_TRUE(j["cost"].is_number());
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(j["message"].is_string());
  EXPECT_EQ(j["case"], "case1");
  EXPECT_TRUE(j["length"].is_number());
  EXPECT_DOUBLE_EQ(j["length"].get<double>(), 14.0);

  EXPECT_EQ(keys(j["metrics"]), (std::set<std::string>{"length", "d_e", "theta_e"}));
  EXPECT_DOUBLE_EQ(j["metrics"]["length"].get<double>(), 14.0);
  EXPECT_DOUBLE_EQ(j["metrics"]["d_e"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["metrics"]["theta_e"].get<double>(), 0.25);

  EXPECT_EQ(keys(j["time_us"]), (std::set<std::string>{"median", "min", "max", "runs"}));
  EXPECT_DOUBLE_EQ(j["time_us"]["median"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(j["time_us"]["min"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["time_us"]["max"].get<double>(), 20.0);
  EXPECT_TRUE(j["time_us"]["runs"].is_number_integer());
  EXPECT_EQ(j["time_us"]["runs"].get<int>(), 3);

  ASSERT_TRUE(j["path"].is_array());
  ASSERT_EQ(j["path"].size(), r.path.size());
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const json& p = j["path"][i];
    ASSERT_TRUE(p.is_array());
    ASSERT_EQ(p.size(), 3u);
    // Shortest round-trip text: the doubles come back bit for bit.
    EXPECT_EQ(p[0].get<double>(), r.path[i].x);
    EXPECT_EQ(p[1].get<double>(), r.path[i].y);
    EXPECT_EQ(p[2].get<double>(), r.path[i].theta);
  }
}

// laneplan plan --repeat: the times of the runs, per phase; an even count's
// median is the mean of the middle two.
TEST(RunTimes, SummarizeGivesMedianMinAndMaxPerPhase) {
  const std::vector<PlanTiming> runs = {
      {40, 4, 20, 10}, {10, 1, 5, 3}, {30, 3, 15, 9}, {20, 2, 10, 4}};
  const RunTimes t = summarize(runs);
  EXPECT_EQ(t.runs, 4);
  EXPECT_EQ(t.total.median, 25.0);
  EXPECT_EQ(t.total.min, 10.0);
  EXPECT_EQ(t.total.max, 40.0);
  EXPECT_EQ(t.mapping.median, 2.5);
  EXPECT_EQ(t.search.max, 20.0);
  EXPECT_EQ(t.path.median, 6.5);
  const RunTimes odd = summarize({runs[0], runs[1], runs[2]});
  EXPECT_EQ(odd.total.median, 30.0);
  const RunTimes none = summarize({});
  EXPECT_EQ(none.runs, 0);
  EXPECT_EQ(none.total.median, 0.0);
}

TEST(OutputJson, FailedPlanKeepsReasonAndHasEmptyPath) {
  PlanResult r;
  r.status = PlanStatus::kStartInObstacle;
  r.message = "start (1, 2) is in \"pillar\"\nline two\\";
  const auto map = Map::build(two_lane_passage());
  const json j = json::parse(plan_to_json(*map, r, run_times(5, 5, 5, 1)));
  EXPECT_EQ(j["status"], "start_in_obstacle");
  EXPECT_EQ(j["message"], r.message);  // escaped and read back unchanged
  EXPECT_TRUE(j["path"].is_array());
  EXPECT_TRUE(j["path"].empty());
  EXPECT_EQ(j["length"].get<double>(), 0.0);
}

TEST(OutputJson, NonFiniteNumbersStayNumbers) {
  PlanResult r = straight_result();
  r.length = std::numeric_limits<double>::infinity();
  r.path[0].theta = std::nan("");
  const auto map = Map::build(two_lane_passage());
  const json j = json::parse(plan_to_json(*map, r, RunTimes{}));
  EXPECT_TRUE(j["length"].is_number());
  EXPECT_TRUE(j["path"][0][2].is_number());
}

TEST(OutputJson, LaneErrorsOfAMapWithoutLanesAreNull) {
  MapData d = two_lane_passage();
  d.lanes.clear();
  const auto map = Map::build(std::move(d));
  const PathMetrics m = compute_metrics(*map, std::vector<Pose2>{{1, 1, 0}, {2, 1, 0}});
  EXPECT_TRUE(std::isnan(m.d_e));
  EXPECT_TRUE(std::isnan(m.theta_e));
  EXPECT_DOUBLE_EQ(m.length, 1.0);
  PlanResult r;
  r.metrics = m;
  const json j = json::parse(plan_to_json(*map, r, RunTimes{}));
  EXPECT_TRUE(j["metrics"]["d_e"].is_null());
  EXPECT_TRUE(j["metrics"]["theta_e"].is_null());
  EXPECT_EQ(j["metrics"]["length"].get<double>(), 1.0);
}

TEST(OutputJson, BatchLineIsOneCompactLineWithTheIdFirst) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r = straight_result();
  r.timing.total_us = 7.5;
  const std::string line = plan_to_json_line(*map, r, R"({"robot":3})");
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.rfind(R"({"id":{"robot":3},)", 0), 0u);
  const json j = json::parse(line);
  EXPECT_EQ(keys(j), (std::set<std::string>{"id", "status", "message", "case", "length", "cost",
                                            "time_us", "route", "legs", "curvature",
                                            "turn_in_place", "warnings", "path"}));
  EXPECT_EQ(j["time_us"].get<double>(), 7.5);
  // With the result's metrics (PlannerOptions::metrics), after cost as in plan_to_json.
  r.metrics = PathMetrics{14.0, 0.1, 0.25, 5};
  const std::string with = plan_to_json_line(*map, r, "1");
  EXPECT_LT(with.find("\"cost\":"), with.find("\"metrics\":")) << with;
  EXPECT_LT(with.find("\"metrics\":"), with.find("\"time_us\":")) << with;
  EXPECT_EQ(json::parse(with)["metrics"],
            json::parse(R"({"length": 14.0, "d_e": 0.1, "theta_e": 0.25})"));
  EXPECT_EQ(j["route"][2], json::parse(R"({"lane": "A", "piece": 1, "length": 6.0})"));
  ASSERT_EQ(j["path"].size(), r.path.size());
  EXPECT_EQ(j["path"][2][0].get<double>(), 10.0);
  EXPECT_TRUE(json::parse(plan_to_json_line(*map, r, ""))["id"].is_null());
}

// --- GeoJSON ----------------------------------------------------------------------------

TEST(OutputGeojson, FeatureCollectionWithPathAndBothCuts) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r = straight_result();
  r.metrics = PathMetrics{14.0, 0.1, 0.25, 5};
  const json j = json::parse(plan_to_geojson(*map, r));

  EXPECT_EQ(j["type"], "FeatureCollection");
  ASSERT_TRUE(j["features"].is_array());
  ASSERT_EQ(j["features"].size(), 4u);  // path, two cuts, one leg
  for (const json& f : j["features"]) {
    EXPECT_EQ(f["type"], "Feature");
    EXPECT_EQ(f["geometry"]["type"], "LineString");
  }

  const json& path = j["features"][0];
  EXPECT_EQ(path["properties"]["role"], "path");
  EXPECT_EQ(path["properties"]["status"], "ok");
  EXPECT_EQ(path["properties"]["case"], "case1");
  EXPECT_DOUBLE_EQ(path["properties"]["length"].get<double>(), 14.0);
  EXPECT_EQ(keys(path["properties"]["metrics"]),
            (std::set<std::string>{"length", "d_e", "theta_e"}));
  EXPECT_EQ(path["properties"]["lanes"], json::array({"A:0", "A:1"}));
  const json& coords = path["geometry"]["coordinates"];
  ASSERT_EQ(coords.size(), r.path.size());
  EXPECT_EQ(coords[2], json::array({10.0, 1.5}));

  const json& start_cut = j["features"][1];
  EXPECT_EQ(start_cut["properties"]["role"], "start_cut");
  EXPECT_EQ(start_cut["geometry"]["coordinates"], json::parse("[[3, 1], [3, 1.5]]"));
  const json& goal_cut = j["features"][2];
  EXPECT_EQ(goal_cut["properties"]["role"], "goal_cut");
  EXPECT_EQ(goal_cut["geometry"]["coordinates"], json::parse("[[16, 1.5], [16, 1]]"));
  const json& leg = j["features"][3];
  EXPECT_EQ(leg["properties"]["role"], "leg");
  EXPECT_EQ(leg["properties"]["leg"], 0);
  EXPECT_EQ(leg["geometry"]["coordinates"], coords);
  EXPECT_EQ(path["properties"]["route"][1],
            json::parse(R"({"lane": "A", "piece": 0, "length": 7.0})"));
}

TEST(OutputGeojson, EveryLegIsDrawn) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r = straight_result();
  // Via (10, 1.5) on lane A: a cut of no length at each side of it.
  r.legs.resize(2);
  r.legs[0].last_point = 2;
  r.legs[0].lanes = {0};
  r.legs[0].goal_cut = {{10, 1.5}, {10, 1.5}};
  r.legs[1] = r.legs[0];
  r.legs[1].first_point = 2;
  r.legs[1].last_point = 4;
  r.legs[1].start_cut = {{10, 1.5}, {10, 1.5}};
  r.legs[1].lanes = {1};
  r.legs[1].goal_cut = r.goal_cut;
  const json j = json::parse(plan_to_geojson(*map, r));
  ASSERT_EQ(j["features"].size(), 5u);
  EXPECT_EQ(j["features"][3]["geometry"]["coordinates"],
            json::parse("[[3, 1], [3, 1.5], [10, 1.5]]"));
  EXPECT_EQ(j["features"][4]["geometry"]["coordinates"],
            json::parse("[[10, 1.5], [16, 1.5], [16, 1]]"));
  EXPECT_EQ(j["features"][3]["properties"]["route"],
            json::parse(R"([{"off_lane": "start_access", "length": 0.5},
                            {"lane": "A", "piece": 0, "length": 7.0}])"));
  EXPECT_EQ(j["features"][4]["properties"]["route"],
            json::parse(R"([{"lane": "A", "piece": 1, "length": 6.0},
                            {"off_lane": "goal_access", "length": 0.5}])"));
}

TEST(OutputGeojson, FailedPlanStillCarriesItsStatus) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r;
  r.status = PlanStatus::kNoPath;
  r.message = "not connected";
  const json j = json::parse(plan_to_geojson(*map, r));
  ASSERT_EQ(j["features"].size(), 3u);
  EXPECT_TRUE(j["features"][0]["geometry"].is_null());
  EXPECT_EQ(j["features"][0]["properties"]["status"], "no_path");
  EXPECT_EQ(j["features"][0]["properties"]["message"], "not connected");
}

TEST(OutputGeojson, OnePointCutIsStillALineString) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r = straight_result();
  r.start_cut = {{3, 1.5}};  // start exactly on the lane
  const json j = json::parse(plan_to_geojson(*map, r));
  EXPECT_EQ(j["features"][1]["geometry"]["coordinates"].size(), 2u);
}

// --- CSV --------------------------------------------------------------------------------

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(OutputCsv, HeaderThenOneRowAPointWithLaneNames) {
  const auto map = Map::build(two_lane_passage());
  const PlanResult r = straight_result();
  const std::vector<std::string> rows = lines(plan_to_csv(*map, r));
  ASSERT_EQ(rows.size(), r.path.size() + 1);
  EXPECT_EQ(rows[0], "x,y,theta,lane_id");
  EXPECT_EQ(rows[1].substr(0, 4), "3,1,");
  EXPECT_EQ(rows[1].back(), ',');  // on the cut: no lane
  EXPECT_EQ(rows[2], "3,1.5,0,A:0");
  EXPECT_EQ(rows[3], "10,1.5,0,A:1");
  // theta of the first row reads back exactly.
  EXPECT_EQ(std::stod(rows[1].substr(4)), M_PI / 2);
}

TEST(OutputCsv, QuotesLaneNamesWithCommasAndQuotes) {
  const auto map = Map::build(two_lane_passage("a,\"b\""));
  PlanResult r = straight_result();
  const std::vector<std::string> rows = lines(plan_to_csv(*map, r));
  EXPECT_EQ(rows[2], "3,1.5,0,\"a,\"\"b\"\":0\"");
}

TEST(OutputCsv, FailedPlanIsHeaderOnly) {
  const auto map = Map::build(two_lane_passage());
  PlanResult r;
  r.status = PlanStatus::kNoPath;
  EXPECT_EQ(plan_to_csv(*map, r), "x,y,theta,lane_id\n");
}

// --- SVG --------------------------------------------------------------------------------

// Checks that every element is closed in order (enough well-formedness to be
// confident a browser will read it) and returns the number of elements.
int check_balanced(const std::string& svg) {
  std::vector<std::string> stack;
  int elements = 0;
  std::size_t pos = 0;
  while ((pos = svg.find('<', pos)) != std::string::npos) {
    const std::size_t end = svg.find('>', pos);
    if (end == std::string::npos) {
      ADD_FAILURE() << "unterminated tag at " << pos;
      return elements;
    }
    const std::string tag = svg.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    const std::string name =
        tag.substr(tag[0] == '/', tag.find_first_of(" />", 1) - (tag[0] == '/'));
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != name) {
        ADD_FAILURE() << "</" << name << "> closes " << (stack.empty() ? "nothing" : stack.back());
        return elements;
      }
      stack.pop_back();
    } else {
      ++elements;
      if (tag.back() != '/') stack.push_back(name);
    }
  }
  EXPECT_TRUE(stack.empty()) << "unclosed <" << (stack.empty() ? "" : stack.back()) << ">";
  return elements;
}

std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> out;
  const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it) {
    out.push_back(std::stod(it->str()));
  }
  return out;
}

/// The opening tag of the first element whose tag contains `marker`; for a marker
/// "<title>..." the element that title belongs to (the tag before it).
std::string element(const std::string& svg, const std::string& marker) {
  const std::size_t at = svg.find(marker);
  if (at == std::string::npos) return "";
  const bool title = marker.rfind("<title>", 0) == 0;
  const std::size_t start = title ? svg.rfind('<', at - 1) : svg.rfind('<', at);
  return svg.substr(start, svg.find('>', start) - start);
}

/// The value of attribute `name` of element(svg, marker); "" when absent.
std::string attribute(const std::string& svg, const std::string& marker, const std::string& name) {
  const std::string tag = element(svg, marker);
  const std::size_t a = tag.find(" " + name + "=\"");
  if (a == std::string::npos) return "";
  const std::size_t v = a + name.size() + 3;
  return tag.substr(v, tag.find('"', v) - v);
}

TEST(OutputSvg, IsWellFormedWithViewBoxPathAndLanes) {
  const auto map = Map::build(two_lane_passage());
  const PlanResult r = straight_result();
  const std::string svg = render_svg(*map, &r);
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u);
  const std::size_t svg_at = svg.find("<svg");
  ASSERT_NE(svg_at, std::string::npos);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_GT(check_balanced(svg), 5);

  // width/height are the viewBox (metres) at 10 pixels a metre.
  const std::vector<double> box = numbers_of(attribute(svg, "<svg", "viewBox"));
  ASSERT_EQ(box.size(), 4u);
  EXPECT_GE(box[2], 20.0);
  EXPECT_GE(box[3], 6.0);
  EXPECT_NEAR(std::stod(attribute(svg, "<svg", "width")), 10 * box[2], 1e-2);
  EXPECT_NEAR(std::stod(attribute(svg, "<svg", "height")), 10 * box[3], 1e-2);

  EXPECT_NE(svg.find("<polyline id=\"path\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"start_cut\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"goal_cut\""), std::string::npos);
  EXPECT_NE(svg.find("<circle id=\"start\""), std::string::npos);
  EXPECT_NE(svg.find("<circle id=\"goal\""), std::string::npos);
  // One arrowed polyline a two-node lane.
  EXPECT_EQ(occurrences(svg, "marker-mid=\"url(#arrow)\""), map->lane_count());
  EXPECT_NE(svg.find("status ok, case1, length 14.00 m"), std::string::npos);
}

TEST(OutputSvg, DrawsTheQuerysViaPointsClosedLanesAndBlockedAreas) {
  const auto map = Map::build(two_lane_passage());
  const PlanResult r = straight_result();
  PlanRequest q;
  q.via = {{5, 1, 0}, {9, 1, 0}};
  q.closed_lanes = {"B"};
  q.blocked = {{{10, 4}, {11, 4}, {11, 5}}};
  const std::string svg = render_svg(*map, r, q);
  check_balanced(svg);
  EXPECT_EQ(occurrences(svg, "<title>via-point "), 2u);
  EXPECT_NE(svg.find("<title>via-point 2</title>"), std::string::npos);
  EXPECT_EQ(occurrences(svg, "<title>blocked in this query: area "), 1u);
  EXPECT_EQ(occurrences(svg, "<title>closed in this query: lane B:"), map->lanes_of("B").size());
  EXPECT_NE(svg.find(">via-point</text>"), std::string::npos);     // in the legend
  EXPECT_NE(svg.find(">blocked area</text>"), std::string::npos);  // in the legend
  // The via-points at y = 1 are drawn at the start's height, 4 m apart.
  const std::string start_y = attribute(svg, "<circle id=\"start\"", "cy");
  ASSERT_FALSE(start_y.empty());
  EXPECT_EQ(attribute(svg, "<title>via-point 1", "cy"), start_y);
  EXPECT_NEAR(std::stod(attribute(svg, "<title>via-point 2", "cx")) -
                  std::stod(attribute(svg, "<title>via-point 1", "cx")),
              4.0, 1e-3);
  // Without a request: none of them, and no legend entries for them.
  const std::string plain = render_svg(*map, &r);
  EXPECT_EQ(plain.find("via-point"), std::string::npos);
  EXPECT_EQ(plain.find("blocked area"), std::string::npos);
}

TEST(OutputSvg, FlipsTheYAxis) {
  const auto map = Map::build(two_lane_passage());
  const PlanResult r = straight_result();
  const std::string svg = render_svg(*map, &r);
  // Lane A (y = 1.5) lies below lane B (y = 4.5) on the map, so further down
  // (larger y) in the picture.
  const std::vector<double> a = numbers_of(attribute(svg, "<title>lane A:0", "points"));
  const std::vector<double> b = numbers_of(attribute(svg, "<title>lane B:0", "points"));
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 6u);
  EXPECT_NEAR(a[1] - b[1], 3.0, 1e-3);
  // The start (y = 1) is 0.5 below lane A.
  const double start_y = std::stod(attribute(svg, "<circle id=\"start\"", "cy"));
  EXPECT_NEAR(start_y - a[1], 0.5, 1e-3);
}

TEST(OutputSvg, ScaleSetsThePixelSize) {
  const auto map = Map::build(two_lane_passage());
  const std::string at10 = render_svg(*map, nullptr);
  const std::string at40 = render_svg(*map, nullptr, SvgOptions{40.0, true});
  // The header band is in pixels, so compare the map's width, which is wide
  // enough here only at the larger scale.
  const double w40 = std::stod(attribute(at40, "<svg", "width"));
  const std::vector<double> box40 = numbers_of(attribute(at40, "<svg", "viewBox"));
  EXPECT_NEAR(w40, 40 * box40[2], 1e-2);
  EXPECT_GT(w40, std::stod(attribute(at10, "<svg", "width")));
}

TEST(OutputSvg, WithoutResultDrawsNoPath) {
  const auto map = Map::build(two_lane_passage());
  PlanResult failed;
  failed.status = PlanStatus::kNoPath;
  failed.message = "start <and> goal & co";
  for (const std::string& svg : {render_svg(*map, nullptr), render_svg(*map, &failed)}) {
    EXPECT_EQ(svg.find("id=\"path\""), std::string::npos);
    check_balanced(svg);
  }
  const std::string svg = render_svg(*map, &failed);
  EXPECT_NE(svg.find("status no_path (start &lt;and&gt; goal &amp; co)"), std::string::npos);
}

TEST(OutputSvg, AreasByKindWithHolesAndClosedLanesDashed) {
  //  y 10 +------------------+
  //       |  passage  +--+   |   the hole (12..14 x 6..8) is cut out of the passage
  //       |           +--+   |
  //       |  ===== closed ==>|   lane C (closed)
  //     0 +------------------+  x 0..20; the intersection 8..12 x 0..10 overlays it
  MapData d;
  PolygonData holed = rect(0, 0, 20, 10);
  holed.holes.push_back({{12, 6}, {14, 6}, {14, 8}, {12, 8}});
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, holed));
  d.areas.push_back(area(AreaKind::kIntersection, "I", 1, rect(8, 0, 12, 10)));
  d.areas.push_back(area(AreaKind::kParking, "K", 2, rect(0, 10, 6, 14)));
  d.areas.push_back(area(AreaKind::kObstacle, "O", 3, rect(2, 6, 3, 7)));
  d.lanes.push_back(lane("C", 4, {{2, 2}, {18, 2}}, /*closed=*/true));
  const auto map = Map::build(d);
  const std::string svg = render_svg(*map, nullptr);
  check_balanced(svg);
  for (const char* kind : {"passage", "intersection", "parking", "obstacle"}) {
    EXPECT_NE(svg.find(std::string("<g id=\"") + kind + "\""), std::string::npos) << kind;
  }
  const std::string passage_d = attribute(svg, "<title>passage feature 0", "d");
  EXPECT_EQ(occurrences(passage_d, "M"), 2u) << passage_d;  // outer ring + hole
  EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
  EXPECT_NE(attribute(svg, "<title>lane C:0", "stroke-dasharray"), "");
  EXPECT_EQ(occurrences(svg, "marker-mid=\"url(#arrow-closed)\""), 1u);
}

// Sum of the rectangle areas in a path of "M x,y h w v h h -w z" pieces.
double rect_area(const std::string& d, std::size_t& rects) {
  const std::regex piece(R"(M[-0-9.]+,[-0-9.]+h([-0-9.]+)v([-0-9.]+)h[-0-9.]+z)");
  double sum = 0;
  rects = 0;
  for (auto it = std::sregex_iterator(d.begin(), d.end(), piece); it != std::sregex_iterator();
       ++it, ++rects) {
    sum += std::stod((*it)[1]) * std::stod((*it)[2]);
  }
  return sum;
}

TEST(OutputSvg, StaticLayerCellsAreMergedIntoFewRectangles) {
  // A 2 m x 2 m pillar in the passage: 1600 obstacle cells at 0.05 m, a few
  // rectangles in the drawing, covering exactly the same area.
  MapData d = two_lane_passage();
  d.areas.push_back(area(AreaKind::kObstacle, "pillar", 3, rect(9, 2, 11, 4)));
  const auto map = Map::build(d);
  const GridView grid = map->static_layer();
  std::size_t obstacle_cells = 0;
  for (int row = 0; row < grid.frame().height; ++row) {
    for (int col = 0; col < grid.frame().width; ++col)
      obstacle_cells += grid.at(col, row) == StaticCell::kObstacle;
  }
  ASSERT_GE(obstacle_cells, 1600u);

  const std::string svg = render_svg(*map, nullptr);
  const std::size_t at = svg.find("id=\"static_obstacles\"");
  ASSERT_NE(at, std::string::npos);
  std::size_t rects = 0;
  const double drawn = rect_area(attribute(svg, "id=\"static_obstacles\"", "d"), rects);
  EXPECT_NEAR(drawn, obstacle_cells * grid.frame().resolution * grid.frame().resolution, 1e-3);
  EXPECT_LT(rects, obstacle_cells / 20)
      << rects << " rectangles for " << obstacle_cells << " cells";

  const std::string plain = render_svg(*map, nullptr, SvgOptions{10.0, false});
  EXPECT_EQ(plain.find("id=\"static_obstacles\""), std::string::npos);
}

TEST(OutputSvg, RefusesABadScale) {
  const auto map = Map::build(two_lane_passage());
  EXPECT_THROW(render_svg(*map, nullptr, SvgOptions{0.0, true}), UsageError);
  EXPECT_THROW(render_svg(*map, nullptr, SvgOptions{std::nan(""), true}), UsageError);
}

}  // namespace
}  // namespace laneplan
