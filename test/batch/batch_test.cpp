// Batch planning (docs/batch.md): the request-line parser, plan_batch against
// Planner::plan one by one, run_batch on streams, and `laneplan batch` run as a
// user would run it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "laneplan/batch.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/plan_output.hpp"
#include "laneplan/planner.hpp"
#include "temp_dir.hpp"

namespace laneplan {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr const char* kPoseShape = "expected [x, y] or [x, y, theta] of finite numbers";

/// parse_request_line's message for a line ("" when it parses).
std::string error_of(const std::string& line) {
  RequestLine out;
  return parse_request_line(line, out);
}

RequestLine parsed(const std::string& line) {
  RequestLine out;
  const std::string error = parse_request_line(line, out);
  EXPECT_EQ(error, "") << line;
  return out;
}

/// {"start": [1, 2], "goal": [3, 4], <members>}
std::string with(const std::string& members) {
  return R"({"start": [1, 2], "goal": [3, 4])" + (members.empty() ? "" : ", " + members) + "}";
}

std::string repeat(const std::string& item, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += (i > 0 ? "," : "") + item;
  return out;
}

// --- parse_request_line: what it accepts --------------------------------------------------

TEST(RequestLine, StartAndGoalWithOrWithoutTheta) {
  const RequestLine r = parsed(R"({"start": [1, 2.5], "goal": [-3e1, 4, 0.5]})");
  EXPECT_EQ(r.id_json, "null");
  EXPECT_EQ(r.request.start.x, 1.0);
  EXPECT_EQ(r.request.start.y, 2.5);
  EXPECT_EQ(r.request.start.theta, 0.0);
  EXPECT_EQ(r.request.goal.x, -30.0);
  EXPECT_EQ(r.request.goal.y, 4.0);
  EXPECT_EQ(r.request.goal.theta, 0.5);
  // A theta given is a heading to meet; one left out leaves it free.
  EXPECT_FALSE(r.request.start_heading);
  EXPECT_TRUE(r.request.goal_heading);
  EXPECT_TRUE(r.request.via.empty());
  EXPECT_TRUE(r.request.closed_lanes.empty());
  EXPECT_TRUE(r.request.blocked.empty());
}

TEST(RequestLine, IdOfEveryJsonTypeKeptAsCompactText) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"7", "7"},
      {"-3", "-3"},
      {"18446744073709551615", "18446744073709551615"},
      {"1.5", "1.5"},
      {"\"r-1\"", "\"r-1\""},
      {"\"a\\\"b\\n\\u00e9\"", "\"a\\\"b\\n\xc3\xa9\""},
      {"true", "true"},
      {"false", "false"},
      {"null", "null"},
      {"[]", "[]"},
      {"{}", "{}"},
      {"[1, \"x\", [null, {}]]", "[1,\"x\",[null,{}]]"},
      {"{\"z\": 1, \"a\": [true], \"m\": {\"k\": \"v\"}}",
       "{\"z\":1,\"a\":[true],\"m\":{\"k\":\"v\"}}"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(parsed(R"({"id": )" + text + R"(, "start": [0, 0], "goal": [1, 1]})").id_json,
              expected)
        << text;
    // The id may come last, too.
    EXPECT_EQ(parsed(with("\"id\": " + text)).id_json, expected) << text;
    // The text is JSON that reads back as the same value.
    EXPECT_EQ(json::parse(expected), json::parse(text)) << text;
  }
}

TEST(RequestLine, IdNestedSixtyFourDeepIsAccepted) {
  const std::string id = std::string(63, '[') + "1" + std::string(63, ']');
  EXPECT_EQ(parsed(with("\"id\": [" + id + "]")).id_json, "[" + id + "]");
}

TEST(RequestLine, ViaCloseAndBlock) {
  const RequestLine r = parsed(with(
      R"("id": "q", "via": [[5, 6], [7, 8, 1.25]], "close": ["L1", "#3"],
         "block": [[[0, 0], [1, 0], [1, 1]], [[2, 2], [3, 2], [3, 3], [2, 3]]])"));
  EXPECT_EQ(r.id_json, "\"q\"");
  ASSERT_EQ(r.request.via.size(), 2u);
  EXPECT_EQ(r.request.via[0].x, 5.0);
  EXPECT_EQ(r.request.via[0].y, 6.0);
  EXPECT_EQ(r.request.via[0].theta, 0.0);
  EXPECT_EQ(r.request.via[1].x, 7.0);
  EXPECT_EQ(r.request.via[1].theta, 1.25);
  EXPECT_EQ(r.request.closed_lanes, (std::vector<std::string>{"L1", "#3"}));
  ASSERT_EQ(r.request.blocked.size(), 2u);
  ASSERT_EQ(r.request.blocked[0].size(), 3u);
  ASSERT_EQ(r.request.blocked[1].size(), 4u);
  EXPECT_EQ(r.request.blocked[1][2], (Point2{3, 3}));
}

TEST(RequestLine, EmptyArraysAndWhitespace) {
  const RequestLine r = parsed(
      " \t{ \"via\" : [ ] , \"close\":[], \"block\":[],"
      "\"start\":[0,0],\"goal\":[1,1]}\r");
  EXPECT_TRUE(r.request.via.empty());
  EXPECT_TRUE(r.request.closed_lanes.empty());
  EXPECT_TRUE(r.request.blocked.empty());
}

TEST(RequestLine, LimitsThemselvesAreAccepted) {
  EXPECT_EQ(parsed(with("\"via\": [" + repeat("[1, 2]", 10000) + "]")).request.via.size(), 10000u);
  EXPECT_EQ(parsed(with("\"close\": [" + repeat("\"L\"", 1000) + "]")).request.closed_lanes.size(),
            1000u);
  EXPECT_EQ(parsed(with("\"block\": [" + repeat("[[0, 0], [1, 0], [0, 1]]", 1000) + "]"))
                .request.blocked.size(),
            1000u);
}

// --- parse_request_line: what it refuses, and the messages ---------------------------------

TEST(RequestLine, MessagesNameTheMemberAndIndex) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"goal": [1, 2]})", "start: required member missing"},
      {R"({"start": [1, 2]})", "goal: required member missing"},
      {R"({"start": "1,2", "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": [1], "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": [], "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": [1, 2, 3, 4], "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": [1, null], "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": [1, [2]], "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": {"x": 1, "y": 2}, "goal": [1, 2]})", std::string("start: ") + kPoseShape},
      {R"({"start": [1, 2], "goal": [1e999, 2]})", std::string("goal: ") + kPoseShape},
      {R"({"start": [1, 2], "goal": [1, 2, true]})", std::string("goal: ") + kPoseShape},
      {with(R"("via": [[1, 2], [3, 4], [5]])"), std::string("via[2]: ") + kPoseShape},
      {with(R"("via": [[1, 2], [3, 4], [5, 6, 7, 8]])"), std::string("via[2]: ") + kPoseShape},
      {with(R"("via": [[1, 2], [3, 4], ["5", 6]])"), std::string("via[2]: ") + kPoseShape},
      {with(R"("via": [[1, 2], 3])"), std::string("via[1]: ") + kPoseShape},
      {with(R"("via": [{"x": 1}])"), std::string("via[0]: ") + kPoseShape},
      {with(R"("via": [[[1, 2]]])"), std::string("via[0]: ") + kPoseShape},
      {with(R"("via": [1, 2])"), std::string("via[0]: ") + kPoseShape},
      {with(R"("via": 5)"), "via: expected an array of [x, y] or [x, y, theta] points"},
      {with(R"("via": {"0": [1, 2]})"), "via: expected an array of [x, y] or [x, y, theta] points"},
      {with(R"("close": "L1")"), "close: expected an array of lane id strings"},
      {with(R"("close": ["L1", 3])"), "close[1]: expected a lane id string"},
      {with(R"("close": ["L1", ["L2"]])"), "close[1]: expected a lane id string"},
      {with(R"("close": [null])"), "close[0]: expected a lane id string"},
      {with(R"("block": [[0, 0], [1, 0], [1, 1]])"),
       "block[0][0]: expected [x, y] of finite numbers"},  // a polygon, not an array of them
      {with(R"("block": [5])"), "block[0]: expected an array of [x, y] points"},
      {with(R"("block": [[[0, 0], [1, 0]]])"),
       "block[0]: a polygon needs at least 3 points, got 2"},
      {with(R"("block": [[[0, 0], [1, 0], [0, 1]], []])"),
       "block[1]: a polygon needs at least 3 points, got 0"},
      {with(R"("block": [[[0, 0], [1, 0], [1, 1]], [[0, 0], [1, 0], [1, 1, 0]]])"),
       "block[1][2]: expected [x, y] of finite numbers"},
      {with(R"("block": [[[0, 0], [1], [1, 1]]])"),
       "block[0][1]: expected [x, y] of finite numbers"},
      {with(R"("block": [[[0, 0], [1, "0"], [1, 1]]])"),
       "block[0][1]: expected [x, y] of finite numbers"},
      {with(R"("block": [[[0, 0], 1, [1, 1]]])"), "block[0][1]: expected [x, y] of finite numbers"},
      {with(R"("block": [[[0, 0], [1, 0], [[1, 1]]]])"),
       "block[0][2]: expected [x, y] of finite numbers"},
      {with(R"("block": [{"type": "Polygon"}])"), "block[0]: expected an array of [x, y] points"},
      {with(R"("block": 1)"),
       "block: expected an array of polygons, each an array of [x, y] points"},
      {with(R"("vias": [[1, 2]])"),
       "\"vias\": unknown member (a request has id, start, goal, via, close, block)"},
      {with(R"("Start": [1, 2])"),
       "\"Start\": unknown member (a request has id, start, goal, via, close, block)"},
      {with(R"("start": [5, 6])"), "\"start\": duplicate member"},
      {with(R"("id": 1, "id": 2)"), "\"id\": duplicate member"},
      {"[1, 2]", "expected a JSON object such as {\"id\": 1, \"start\": [x, y], \"goal\": [x, y]}"},
      {"5", "expected a JSON object such as {\"id\": 1, \"start\": [x, y], \"goal\": [x, y]}"},
      {"null", "expected a JSON object such as {\"id\": 1, \"start\": [x, y], \"goal\": [x, y]}"},
  };
  for (const auto& [line, message] : cases) EXPECT_EQ(error_of(line), message) << line;
}

TEST(RequestLine, FirstProblemInTheLineIsTheMessage) {
  EXPECT_EQ(error_of(R"({"vias": [], "start": "x"})"),
            "\"vias\": unknown member (a request has id, start, goal, via, close, block)");
  EXPECT_EQ(error_of(R"({"start": "x", "vias": []})"), std::string("start: ") + kPoseShape);
}

TEST(RequestLine, SyntaxErrors) {
  for (const std::string line :
       {"", "   ", "{", R"({"start": [1, 2], "goal": [3, 4])",
        R"({"start": [1, 2], "goal": [3, 4]} x)", R"({"start": [1, 2], "goal": [3, 4]}{})",
        R"({start: [1, 2]})", R"({"start": [1, 2,], "goal": [3, 4]})",
        R"({"start": [NaN, 2], "goal": [3, 4]})",
        "{\"id\": \"\xff\", \"start\": [1, 2], \"goal\": [3, 4]}",
        R"({"start": [1, 2], "goal": [3, 4]} // comment)"}) {
    EXPECT_THAT(error_of(line), HasSubstr("invalid JSON: ")) << line;
  }
  // The column, not "line 1": the batch answer has the line number.
  const std::string e = error_of(R"({"start": [1, 2], "goal": [3, x]})");
  EXPECT_THAT(e, HasSubstr("column 31"));  // of the x
  EXPECT_THAT(e, ::testing::Not(HasSubstr("line 1")));
  EXPECT_THAT(e, ::testing::Not(HasSubstr("json.exception")));
}

TEST(RequestLine, SyntaxErrorsNameTheMemberBeingRead) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"start": [1, 2], "goal": [3, x]})", "goal: invalid JSON: "},
      {with(R"("via": [[1, 2], [3, 4 5]])"), "via[1]: invalid JSON: "},
      {with(R"("via": [[1, 2] [3, 4]])"), "via: invalid JSON: "},
      {with(R"("close": ["a" "b"])"), "close: invalid JSON: "},
      {with(R"("block": [[[0, 0], [1, 0], [0, 1]], [[0, 0], [1 0]]])"),
       "block[1][1]: invalid JSON: "},
      {with(R"("block": [[[0, 0], [1, 0], [0, 1]] [[0, 0]]])"), "block: invalid JSON: "},
      {with(R"("block": [[[0, 0], [1, 0], [0, 1]], [[0, 0] [1, 0]]])"), "block[1]: invalid JSON: "},
      {with(R"("id": {"a": [1, }})"), "id: invalid JSON: "},
      {with(R"("vias": [1, }})"), "vias: invalid JSON: "},
      {R"({"start": [1, 2] "goal": [3, 4]})", "invalid JSON: "},
      {R"({"id": 1 "goal": [3, 4]})", "invalid JSON: "},
  };
  for (const auto& [line, prefix] : cases) EXPECT_THAT(error_of(line), StartsWith(prefix)) << line;
  // A number too large for a double.
  EXPECT_EQ(error_of(R"({"start": [1e999, 2], "goal": [3, 4]})"),
            std::string("start: ") + kPoseShape);
  EXPECT_EQ(error_of(with(R"("block": [[[0, 0], [1, -1e400], [0, 1]]])")),
            "block[0][1]: expected [x, y] of finite numbers");
  EXPECT_EQ(error_of(with(R"("id": [1e999])")),
            "id: invalid JSON: number overflow parsing '1e999'");
}

TEST(RequestLine, BlockedPolygonsAreCheckedByValidateBlocked) {
  // A bow tie and a repeated vertex: validate_blocked's own message, under "block".
  for (const std::string polygons :
       {R"([[0, 0], [1, 1], [1, 0], [0, 1]])", R"([[0, 0], [1, 0], [1, 0], [0, 1]])",
        R"([[0, 0], [1, 0], [2, 0]])"}) {
    std::vector<Ring> rings(1);
    for (const auto& p : json::parse(polygons)) {
      rings[0].push_back({p[0].get<double>(), p[1].get<double>()});
    }
    std::string expected;
    try {
      validate_blocked(rings);
    } catch (const UsageError& e) {
      expected = std::string("block: ") + e.what();
    }
    ASSERT_NE(expected, "") << polygons << ": validate_blocked accepts it";
    EXPECT_EQ(error_of(with("\"block\": [" + polygons + "]")), expected);
  }
}

TEST(RequestLine, LongArraysAreRefusedWithTheLimit) {
  EXPECT_EQ(error_of(with("\"via\": [" + repeat("[1, 2]", 10001) + "]")),
            "via: more than 10000 via points");
  EXPECT_EQ(error_of(with("\"close\": [" + repeat("\"L\"", 1001) + "]")),
            "close: more than 1000 lane ids");
  EXPECT_EQ(error_of(with("\"block\": [" + repeat("[[0, 0], [1, 0], [0, 1]]", 1001) + "]")),
            "block: more than 1000 polygons");
  EXPECT_EQ(
      error_of(with("\"block\": [[[0, 0], [1, 0], [0, 1]], [" + repeat("[1, 2]", 1001) + "]]")),
      "block[1]: more than 1000 points");
}

TEST(RequestLine, DeepNestingIsRefusedWithoutRecursion) {
  const std::size_t deep = 1000000;
  EXPECT_EQ(error_of(with("\"id\": " + std::string(65, '[') + std::string(65, ']'))),
            "id: nested deeper than 64 levels");
  EXPECT_EQ(error_of(with("\"id\": " + std::string(deep, '[') + std::string(deep, ']'))),
            "id: nested deeper than 64 levels");
  EXPECT_EQ(error_of(with("\"via\": " + std::string(deep, '[') + std::string(deep, ']'))),
            std::string("via[0]: ") + kPoseShape);
  EXPECT_EQ(error_of(with("\"x\": " + std::string(deep, '[') + std::string(deep, ']'))),
            "\"x\": unknown member (a request has id, start, goal, via, close, block)");
  EXPECT_THAT(error_of(std::string(deep, '[') + std::string(deep, ']')),
              StartsWith("expected a JSON object"));
  EXPECT_THAT(error_of(std::string(deep, '[')), StartsWith("invalid JSON: "));
  EXPECT_THAT(error_of("{\"id\":" + std::string(deep, '{')), StartsWith("id: invalid JSON: "));
}

TEST(RequestLine, IdIsKeptWhenTheRestIsBad) {
  RequestLine out;
  EXPECT_EQ(parse_request_line(R"({"id": "r7", "start": [1]})", out),
            std::string("start: ") + kPoseShape);
  EXPECT_EQ(out.id_json, "\"r7\"");
  // After the problem, too.
  EXPECT_NE(parse_request_line(R"({"vias": [], "start": [1, 2], "id": [3, {"a": 4}]})", out), "");
  EXPECT_EQ(out.id_json, "[3,{\"a\":4}]");
  // Before a syntax error.
  EXPECT_THAT(parse_request_line(R"({"id": 3, "start": [1, 2], "goal": [)", out),
              StartsWith("goal: invalid JSON: "));
  EXPECT_EQ(out.id_json, "3");
  // An id that is itself bad is not kept.
  EXPECT_NE(parse_request_line(with("\"id\": " + std::string(70, '[') + std::string(70, ']')), out),
            "");
  EXPECT_EQ(out.id_json, "null");
  // The request is left empty.
  EXPECT_NE(parse_request_line(with(R"("via": [[1, 2]], "close": [1])"), out), "");
  EXPECT_TRUE(out.request.via.empty());
  EXPECT_EQ(out.request.start.x, 0.0);
}

TEST(RequestLine, OutIsResetBetweenLines) {
  RequestLine out;
  ASSERT_EQ(parse_request_line(with(R"("id": 1, "via": [[1, 2]], "close": ["A"])"), out), "");
  ASSERT_EQ(parse_request_line(with(""), out), "");
  EXPECT_EQ(out.id_json, "null");
  EXPECT_TRUE(out.request.via.empty());
  EXPECT_TRUE(out.request.closed_lanes.empty());
}

TEST(RequestLine, MessagesStayShort) {
  const std::string key(100000, 'k');
  const std::string e1 = error_of(with("\"" + key + "\": 1"));
  EXPECT_THAT(e1, HasSubstr("unknown member"));
  EXPECT_LT(e1.size(), 200u);
  const std::string e2 = error_of("{\"id\": \"" + std::string(1000000, 'v'));
  EXPECT_THAT(e2, StartsWith("id: invalid JSON: "));
  EXPECT_LT(e2.size(), 300u);
}

TEST(RequestLine, LineLongerThan64MiBIsRefusedUnread) {
  std::string line = with("\"id\": 1");
  line.append((std::size_t{64} << 20) + 1 - line.size(), ' ');
  RequestLine out;
  EXPECT_EQ(parse_request_line(line, out),
            "the line is longer than 64 MiB (" + std::to_string(line.size()) + " bytes)");
  line.pop_back();  // exactly 64 MiB: read
  EXPECT_EQ(parse_request_line(line, out), "");
  EXPECT_EQ(out.id_json, "1");
}

// --- plan_batch -------------------------------------------------------------------------

const std::shared_ptr<const Map>& demo_map() {
  static const std::shared_ptr<const Map> map = Map::build(generate_garage(GarageSpec{}));
  return map;
}

constexpr std::size_t kRequests = 200;
constexpr std::size_t kRefusedEvery = 13;  ///< requests 0, 13, 26, ... close an unknown lane

/// 200 random demo-garage requests: some with a via point, a closed lane, a
/// blocked square; every 13th closes a lane that does not exist.
std::vector<PlanRequest> demo_requests(const Map& map) {
  const auto starts = sample_free_points(map, kRequests, 101);
  const auto goals = sample_free_points(map, kRequests, 102);
  const auto vias = sample_free_points(map, kRequests, 103);
  const auto blocks = sample_free_points(map, kRequests, 104);
  EXPECT_EQ(starts.size(), kRequests);
  EXPECT_EQ(goals.size(), kRequests);
  std::vector<PlanRequest> requests(std::min(starts.size(), goals.size()));
  for (std::size_t i = 0; i < requests.size(); ++i) {
    PlanRequest& r = requests[i];
    r.start = {starts[i].x, starts[i].y, 0.0};
    r.goal = {goals[i].x, goals[i].y, 0.1 * static_cast<double>(i)};
    if (i % 5 == 1 && i < vias.size()) r.via.push_back({vias[i].x, vias[i].y, 0.0});
    if (i % 7 == 2) r.closed_lanes.push_back(map.data().lanes[i % map.data().lanes.size()].id);
    if (i % 11 == 3 && i < blocks.size()) {
      const Point2 c = blocks[i];
      r.blocked.push_back({{c.x - 0.5, c.y - 0.5},
                           {c.x + 0.5, c.y - 0.5},
                           {c.x + 0.5, c.y + 0.5},
                           {c.x - 0.5, c.y + 0.5}});
    }
    if (i % kRefusedEvery == 0) r.closed_lanes.push_back("no-such-lane");
  }
  return requests;
}

void expect_same_points(const std::vector<Point2>& a, const std::vector<Point2>& b,
                        const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << what << " point " << i;
}

void expect_same(const PlanResult& got, const PlanResult& want, const std::string& what) {
  EXPECT_EQ(got.status, want.status) << what;
  EXPECT_EQ(got.message, want.message) << what;
  EXPECT_EQ(got.plan_case, want.plan_case) << what;
  EXPECT_EQ(got.length, want.length) << what;
  EXPECT_EQ(got.cost, want.cost) << what;
  EXPECT_EQ(got.lanes, want.lanes) << what;
  EXPECT_EQ(got.curvature.max, want.curvature.max) << what;
  EXPECT_EQ(got.curvature.rms, want.curvature.rms) << what;
  expect_same_points(got.start_cut, want.start_cut, what + " start_cut");
  expect_same_points(got.goal_cut, want.goal_cut, what + " goal_cut");
  ASSERT_EQ(got.path.size(), want.path.size()) << what;
  for (std::size_t i = 0; i < want.path.size(); ++i) {
    EXPECT_EQ(got.path[i].x, want.path[i].x) << what << " path " << i;
    EXPECT_EQ(got.path[i].y, want.path[i].y) << what << " path " << i;
    EXPECT_EQ(got.path[i].theta, want.path[i].theta) << what << " path " << i;
    EXPECT_EQ(got.path[i].lane, want.path[i].lane) << what << " path " << i;
  }
  ASSERT_EQ(got.legs.size(), want.legs.size()) << what;
  for (std::size_t k = 0; k < want.legs.size(); ++k) {
    const PlanLeg& g = got.legs[k];
    const PlanLeg& w = want.legs[k];
    EXPECT_EQ(g.status, w.status) << what << " leg " << k;
    EXPECT_EQ(g.message, w.message) << what << " leg " << k;
    EXPECT_EQ(g.plan_case, w.plan_case) << what << " leg " << k;
    EXPECT_EQ(g.length, w.length) << what << " leg " << k;
    EXPECT_EQ(g.cost, w.cost) << what << " leg " << k;
    EXPECT_EQ(g.first_point, w.first_point) << what << " leg " << k;
    EXPECT_EQ(g.last_point, w.last_point) << what << " leg " << k;
    EXPECT_EQ(g.lanes, w.lanes) << what << " leg " << k;
  }
}

TEST(PlanBatch, AnswersEqualPlanningOneByOneOnOneTwoAndFourThreads) {
  const Planner planner(demo_map());
  const std::vector<PlanRequest> requests = demo_requests(planner.map());
  ASSERT_EQ(requests.size(), kRequests);
  std::vector<BatchAnswer> expected(requests.size());
  std::size_t refused = 0, ok = 0, with_via = 0;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    try {
      expected[i].result = planner.plan(requests[i]);
    } catch (const UsageError& e) {
      expected[i].refused = true;
      expected[i].message = e.what();
    }
    refused += expected[i].refused ? 1 : 0;
    ok += expected[i].result.ok() ? 1 : 0;
    with_via += expected[i].result.ok() && requests[i].via.size() == 1 ? 1 : 0;
  }
  // The requests are what they are meant to be: refused exactly where an unknown
  // lane is closed, most of the others planned, via points among them.
  EXPECT_EQ(refused, (kRequests + kRefusedEvery - 1) / kRefusedEvery);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    EXPECT_EQ(expected[i].refused, i % kRefusedEvery == 0) << "request " << i;
  }
  EXPECT_GT(ok, kRequests * 3 / 4);
  EXPECT_GT(with_via, 20u);

  for (const int threads : {1, 2, 4}) {
    BatchOptions options;
    options.threads = threads;
    const std::vector<BatchAnswer> answers = plan_batch(planner, requests, options);
    ASSERT_EQ(answers.size(), requests.size()) << threads << " threads";
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const std::string what = std::to_string(threads) + " threads, request " + std::to_string(i);
      EXPECT_EQ(answers[i].refused, expected[i].refused) << what;
      EXPECT_EQ(answers[i].message, expected[i].message) << what;
      if (answers[i].refused) {
        EXPECT_THAT(answers[i].message, HasSubstr("no-such-lane")) << what;
      }
      expect_same(answers[i].result, expected[i].result, what);
    }
  }
}

TEST(PlanBatch, ThreadsOutOfRangeAreAUsageError) {
  const Planner planner(demo_map());
  const std::vector<PlanRequest> requests(1);
  for (const int threads : {-1, 257}) {
    BatchOptions options;
    options.threads = threads;
    EXPECT_THROW(plan_batch(planner, requests, options), UsageError) << threads;
    std::istringstream in;
    std::ostringstream out;
    EXPECT_THROW(run_batch(planner, in, out, options), UsageError) << threads;
  }
  BatchOptions options;
  options.threads = 256;
  EXPECT_EQ(plan_batch(planner, requests, options).size(), 1u);
  options.threads = 0;  // one per core
  EXPECT_EQ(plan_batch(planner, requests, options).size(), 1u);
  EXPECT_TRUE(plan_batch(planner, {}, options).empty());
}

TEST(PlanBatch, ProgressFromTheCallingThreadEndsWithAll) {
  const Planner planner(demo_map());
  const std::vector<PlanRequest> requests = demo_requests(planner.map());
  BatchOptions options;
  options.threads = 2;
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const std::thread::id caller = std::this_thread::get_id();
  bool other_thread = false;
  options.progress = [&](std::size_t done, std::size_t total) {
    other_thread = other_thread || std::this_thread::get_id() != caller;
    calls.emplace_back(done, total);
  };
  plan_batch(planner, requests, options);
  EXPECT_FALSE(other_thread);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back(), std::make_pair(requests.size(), requests.size()));
  for (std::size_t k = 1; k < calls.size(); ++k) EXPECT_LE(calls[k - 1].first, calls[k].first);
}

TEST(PlanBatch, AThrowingProgressCallbackStopsTheBatch) {
  // Slow requests (every lane closed: each one planned on the whole-map grid), so
  // that the batch lasts several progress periods.
  const Planner planner(demo_map());
  std::vector<std::string> every_lane;
  for (const LaneData& lane : planner.map().data().lanes) every_lane.push_back(lane.id);
  const auto pts = sample_free_points(planner.map(), 2 * 24, 55);
  ASSERT_EQ(pts.size(), 2u * 24);
  std::vector<PlanRequest> requests(24);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    requests[i].start = {pts[2 * i].x, pts[2 * i].y, 0.0};
    requests[i].goal = {pts[2 * i + 1].x, pts[2 * i + 1].y, 0.0};
    requests[i].closed_lanes = every_lane;
  }
  BatchOptions options;
  options.threads = 2;
  std::size_t first_done = requests.size() + 1;
  std::thread::id called_from;
  options.progress = [&](std::size_t done, std::size_t) {
    first_done = done;
    called_from = std::this_thread::get_id();
    throw std::runtime_error("stop");
  };
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(plan_batch(planner, requests, options), std::runtime_error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Thrown while waiting, not at the end, on the calling thread: the workers stopped early.
  EXPECT_LT(first_done, requests.size());
  EXPECT_EQ(called_from, std::this_thread::get_id());
  // Planned alone, the batch takes this much longer.
  options.progress = nullptr;
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<BatchAnswer> all = plan_batch(planner, requests, options);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  for (const BatchAnswer& a : all) EXPECT_EQ(a.result.plan_case, PlanCase::kFallback);
  EXPECT_LT(seconds, full) << "stopped after " << seconds << " s, the whole batch " << full << " s";
}

// --- run_batch --------------------------------------------------------------------------

/// The lines of a text, without their '\n'.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// A request line from start to goal with an id.
std::string request_line(const std::string& id_json, const Point2& s, const Point2& g) {
  return json{{"id", json::parse(id_json)}, {"start", {s.x, s.y}}, {"goal", {g.x, g.y}}}.dump();
}

json without_time(json j) {
  j.erase("time_us");
  return j;
}

TEST(RunBatch, OneAnswerLineEachInOrderBadLinesWithTheirNumber) {
  const Planner planner(demo_map());
  const auto pts = sample_free_points(planner.map(), 4, 7);
  ASSERT_EQ(pts.size(), 4u);
  const std::string input =
      request_line("\"a\"", pts[0], pts[1]) + "\n" +                               // line 1
      "\n" +                                                                       // 2: blank
      "{\"start\": [1, 2]\n" +                                                     // 3: not JSON
      "   \t\r\n" +                                                                // 4: blank
      R"({"id": 5, "start": [1, 2], "goal": [3, 4], "close": ["nope"]})" + "\n" +  // 5: refused
      R"({"id": 6, "start": [1, 2], "goal": [3, 4], "vias": []})" + "\n" +         // 6
      request_line("[7]", pts[2], pts[3]) + "\r\n" +                               // 7: CRLF
      request_line("8", pts[1], pts[0]);  // 8: no final '\n'
  for (const int threads : {1, 3}) {
    std::istringstream in(input);
    std::ostringstream out;
    BatchOptions options;
    options.threads = threads;
    const BatchSummary summary = run_batch(planner, in, out, options);
    EXPECT_EQ(summary.lines, 6u);
    EXPECT_EQ(summary.bad_requests, 3u);
    EXPECT_EQ(summary.planned_ok, 3u);
    const std::vector<std::string> lines = lines_of(out.str());
    ASSERT_EQ(lines.size(), 6u) << out.str();
    std::vector<json> answers;
    for (const std::string& line : lines) answers.push_back(json::parse(line));
    EXPECT_EQ(answers[0]["id"], "a");
    EXPECT_EQ(answers[0]["status"], "ok");
    EXPECT_EQ(answers[0].count("line"), 0u);
    EXPECT_EQ(answers[1], (json{{"id", nullptr},
                                {"line", 3},
                                {"status", "bad_request"},
                                {"message", error_of("{\"start\": [1, 2]")}}));
    EXPECT_EQ(answers[2]["id"], 5);
    EXPECT_EQ(answers[2]["line"], 5);
    EXPECT_EQ(answers[2]["status"], "bad_request");
    EXPECT_THAT(answers[2]["message"].get<std::string>(), HasSubstr("nope"));
    EXPECT_EQ(answers[3]["id"], 6);
    EXPECT_EQ(answers[3]["line"], 6);
    EXPECT_EQ(answers[3]["status"], "bad_request");
    EXPECT_THAT(answers[3]["message"].get<std::string>(), StartsWith("\"vias\": unknown member"));
    EXPECT_EQ(answers[4]["id"], json::parse("[7]"));
    EXPECT_EQ(answers[5]["id"], 8);
    // A good answer is plan_to_json_line of the request (time_us aside).
    RequestLine r;
    ASSERT_EQ(parse_request_line(request_line("8", pts[1], pts[0]), r), "");
    EXPECT_EQ(without_time(answers[5]), without_time(json::parse(plan_to_json_line(
                                            planner.map(), planner.plan(r.request), r.id_json))));
    // "id" comes first in every line.
    for (const std::string& line : lines) EXPECT_THAT(line, StartsWith("{\"id\":")) << line;
  }
}

// With PlannerOptions::metrics (`laneplan batch --metrics`) an answer line
// carries the plan's metrics (PlanResult::metrics): those of compute_metrics on
// the path it answers with. Without it, none.
TEST(RunBatch, AnswersCarryTheMetricsWithTheOption) {
  PlannerOptions options;
  options.metrics = true;
  const Planner planner(demo_map(), options);
  const auto pts = sample_free_points(planner.map(), 2, 11);
  ASSERT_EQ(pts.size(), 2u);
  const std::string line = request_line("1", pts[0], pts[1]) + "\n";
  std::istringstream plain_in(line);
  std::ostringstream plain_out;
  run_batch(Planner(demo_map()), plain_in, plain_out);
  EXPECT_EQ(json::parse(plain_out.str()).count("metrics"), 0u) << plain_out.str();
  std::istringstream in(line);
  std::ostringstream out;
  run_batch(planner, in, out);
  const json j = json::parse(out.str());
  ASSERT_EQ(j["status"], "ok") << out.str();
  const PathMetrics m = compute_metrics(
      planner.map(), planner.plan(Pose2{pts[0].x, pts[0].y, 0}, Pose2{pts[1].x, pts[1].y, 0}).path);
  EXPECT_GT(m.length, 0.0);
  EXPECT_EQ(j["metrics"]["length"].get<double>(), m.length);
  EXPECT_EQ(j["metrics"]["d_e"].get<double>(), m.d_e);
  EXPECT_EQ(j["metrics"]["theta_e"].get<double>(), m.theta_e);
  std::vector<Point2> path;
  for (const json& p : j["path"]) path.push_back({p[0].get<double>(), p[1].get<double>()});
  EXPECT_EQ(path.size(), m.points);
}

TEST(RunBatch, ALineLongerThan64MiBIsABadRequestAndTheNextOneIsAnswered) {
  const Planner planner(demo_map());
  const auto pts = sample_free_points(planner.map(), 2, 9);
  ASSERT_EQ(pts.size(), 2u);
  const std::size_t too_long = (std::size_t{64} << 20) + 10;
  std::string input = "\n" + std::string(too_long, 'x') + "\n" + request_line("2", pts[0], pts[1]);
  std::istringstream in(std::move(input));
  std::ostringstream out;
  const BatchSummary summary = run_batch(planner, in, out);
  EXPECT_EQ(summary.lines, 2u);
  EXPECT_EQ(summary.bad_requests, 1u);
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(json::parse(lines[0]), (json{{"id", nullptr},
                                         {"line", 2},
                                         {"status", "bad_request"},
                                         {"message", "the line is longer than 64 MiB (" +
                                                         std::to_string(too_long) + " bytes)"}}));
  EXPECT_EQ(json::parse(lines[1])["id"], 2);
  EXPECT_EQ(json::parse(lines[1])["status"], "ok");
}

TEST(RunBatch, ManyChunksKeepTheOrderAndProgressCountsThem) {
  const Planner planner(demo_map());
  const std::size_t n = 5000;  // more than two chunks of 2048
  const auto pts = sample_free_points(planner.map(), 2, 21);
  ASSERT_EQ(pts.size(), 2u);
  std::string input;
  for (std::size_t i = 0; i < n; ++i) {
    // Every 1000th line is bad; the rest plan the same query, start = goal (cheap).
    input += i % 1000 == 999 ? "{\"id\": " + std::to_string(i) + "}\n"
                             : request_line(std::to_string(i), pts[0], pts[0]) + "\n";
  }
  std::istringstream in(input);
  std::ostringstream out;
  BatchOptions options;
  options.threads = 2;
  std::size_t last_answered = 0, last_read = 0, calls = 0;
  options.progress = [&](std::size_t answered, std::size_t read) {
    EXPECT_LE(answered, read);
    EXPECT_GE(answered, last_answered);
    last_answered = answered;
    last_read = read;
    ++calls;
  };
  const BatchSummary summary = run_batch(planner, in, out, options);
  EXPECT_EQ(summary.lines, n);
  EXPECT_EQ(summary.bad_requests, n / 1000);
  EXPECT_GE(calls, 3u);  // once a chunk at least
  EXPECT_EQ(last_answered, n);
  EXPECT_EQ(last_read, n);
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const json a = json::parse(lines[i]);
    ASSERT_EQ(a["id"], i) << lines[i];
    if (i % 1000 == 999) {
      EXPECT_EQ(a["line"], i + 1);
      EXPECT_EQ(a["message"], "start: required member missing");
    }
  }
}

TEST(RunBatch, EmptyInputGivesNoLines) {
  const Planner planner(demo_map());
  std::istringstream in("\n\n  \n");
  std::ostringstream out;
  const BatchSummary summary = run_batch(planner, in, out);
  EXPECT_EQ(summary.lines, 0u);
  EXPECT_EQ(out.str(), "");
}

// --- laneplan batch ---------------------------------------------------------------------

using test::describe;
using test::laneplan;
using test::q;
using test::slurp;
using test::TempDir;

const std::string& garage_manifest() {
  static const std::string path = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";
  return path;
}

/// n request lines between random free points of the bundled garage, ids "q<i>".
std::string garage_requests(std::size_t n) {
  static const auto map = Map::build(io::load_map(garage_manifest()));
  const auto starts = sample_free_points(*map, n, 31);
  const auto goals = sample_free_points(*map, n, 32);
  std::string text;
  for (std::size_t i = 0; i < std::min(starts.size(), goals.size()); ++i) {
    text += request_line("\"q" + std::to_string(i) + "\"", starts[i], goals[i]) + "\n";
  }
  return text;
}

TEST(BatchCli, AllGoodFileExitsZeroWithOneLineEachInOrder) {
  const TempDir dir("batch");
  const std::size_t n = 40;
  const std::string queries = dir.write("q.jsonl", garage_requests(n));
  const std::string answers = dir.path("r.jsonl");
  const test::CliRun r = laneplan("batch " + q(garage_manifest()) + " --queries " + q(queries) +
                                  " --threads 2 -o " + q(answers));
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("40 requests"));
  const std::vector<std::string> lines = lines_of(slurp(answers));
  ASSERT_EQ(lines.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const json a = json::parse(lines[i]);
    EXPECT_EQ(a["id"], "q" + std::to_string(i));
    EXPECT_NE(a["status"], "bad_request");
  }
  // To stdout without -o, and the same answers whatever the thread count.
  const test::CliRun one =
      laneplan("batch " + q(garage_manifest()) + " --queries " + q(queries) + " --threads 1");
  ASSERT_EQ(one.code, 0) << describe(one);
  const std::vector<std::string> stdout_lines = lines_of(one.out);
  ASSERT_EQ(stdout_lines.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(without_time(json::parse(stdout_lines[i])), without_time(json::parse(lines[i])));
  }
}

TEST(BatchCli, BadLinesAreAnsweredWithTheirLineNumberAndExitTwo) {
  const TempDir dir("batch");
  const std::string good = garage_requests(3);
  const std::vector<std::string> g = lines_of(good);
  ASSERT_EQ(g.size(), 3u);
  const std::string queries =
      dir.write("q.jsonl", g[0] + "\n" + "not json\n" + "\n" + g[1] + "\n" +
                               R"({"id": "x", "start": [1, 2], "goal": [3, 4], "close": ["L?"]})" +
                               "\n" + R"({"id": "y", "start": [1, 2]})" + "\n" + g[2] + "\n");
  const test::CliRun r = laneplan("batch " + q(garage_manifest()) + " --queries " + q(queries));
  ASSERT_EQ(r.code, 2) << describe(r);
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 6u) << r.out;
  const std::vector<std::pair<json, int>> expected = {{"q0", 0}, {nullptr, 2}, {"q1", 0},
                                                      {"x", 5},  {"y", 6},     {"q2", 0}};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const json a = json::parse(lines[i]);
    EXPECT_EQ(a["id"], expected[i].first) << lines[i];
    if (expected[i].second > 0) {
      EXPECT_EQ(a["line"], expected[i].second) << lines[i];
      EXPECT_EQ(a["status"], "bad_request") << lines[i];
      EXPECT_TRUE(a["message"].is_string()) << lines[i];
    } else {
      EXPECT_EQ(a.count("line"), 0u) << lines[i];
    }
  }
  EXPECT_EQ(json::parse(lines[4])["message"], "goal: required member missing");
}

TEST(BatchCli, UnusableFilesAndArgumentsExitTwoNamingThem) {
  const TempDir dir("batch");
  const std::string queries = dir.write("q.jsonl", garage_requests(2));
  const std::string missing = dir.path("missing.jsonl");
  test::CliRun r = laneplan("batch " + q(garage_manifest()) + " --queries " + q(missing));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("cannot read " + missing));
  r = laneplan("batch " + q(dir.path("nomap.yaml")) + " --queries " + q(queries));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("nomap.yaml"));
  const std::string bad_map = dir.write("bad.yaml", "laneplan_map: 1\nsemantic: nowhere.geojson\n");
  r = laneplan("batch " + q(bad_map) + " --queries " + q(queries));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("bad map"));
  r = laneplan("batch " + q(garage_manifest()) + " --queries " + q(queries) + " -o " +
               q(dir.path("no/such/dir/r.jsonl")));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("cannot write " + dir.path("no/such/dir/r.jsonl")));
  r = laneplan("batch " + q(garage_manifest()) + " --queries " + q(queries) + " --threads 257");
  EXPECT_EQ(r.code, 2) << describe(r);
  r = laneplan("batch " + q(garage_manifest()));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--queries"));
}

TEST(BatchCli, NoProgressLineWhenStderrIsNotATerminal) {
  const TempDir dir("batch");
  const std::string queries = dir.write("q.jsonl", garage_requests(3));
  const test::CliRun r = laneplan("batch " + q(garage_manifest()) + " --queries " + q(queries));
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
}

TEST(BatchCli, ProgressLineWhenStderrIsATerminal) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no script(1) to give the command a terminal";
  }
  const TempDir dir("batch");
  const std::string queries = dir.write("q.jsonl", garage_requests(3));
  const std::string answers = dir.path("r.jsonl");
  const std::string terminal = dir.path("terminal.txt");
  // script(1) runs the command on a pseudo-terminal and copies what it shows.
  const std::string command = q(LANEPLAN_CLI) + " batch " + q(garage_manifest()) + " --queries " +
                              q(queries) + " -o " + q(answers);
  const int status =
      std::system(("script -qec " + q(command) + " /dev/null >" + q(terminal) + " 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(terminal);
  EXPECT_THAT(slurp(terminal), HasSubstr("\rlaneplan batch: 3 requests answered, 3 read"));
  EXPECT_EQ(lines_of(slurp(answers)).size(), 3u);
}

}  // namespace
}  // namespace laneplan
