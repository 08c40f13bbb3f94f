// Tests of the `laneplan` command-line tool: its output formats, exit codes and
// messages, run as a user would run it (a child process) on a tiny map written
// here and on the demo garage.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "demo_garage.hpp"
#include "laneplan/version.hpp"

namespace {

using laneplan::test::kDemoGarage;

namespace fs = std::filesystem;
using laneplan::test::CliRun;
using laneplan::test::describe;
using laneplan::test::laneplan;
using laneplan::test::q;
using laneplan::test::scratch;
using laneplan::test::slurp;
using nlohmann::json;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The tiny map: a two-lane passage with a pillar between the lanes.
//
//  y 6 +--------------------------------------+
//      |   B:1 <--------- B:0 <---------      |  B: (18,4.5) -> (10,4.5) -> (2,4.5)
//      |                [##]                  |  pillar 9..11 x 2.5..3.5
//      |   ---------> A:0 ---------> A:1      |  A: (2,1.5) -> (10,1.5) -> (18,1.5)
//    0 +--------------------------------------+
//      0                                     20  x
constexpr const char* kTinyFeatures = R"(
  {"type": "Feature", "properties": {"kind": "passage", "id": "P"},
   "geometry": {"type": "Polygon", "coordinates": [[[0,0],[20,0],[20,6],[0,6],[0,0]]]}},
  {"type": "Feature", "properties": {"kind": "lane", "id": "A"},
   "geometry": {"type": "LineString", "coordinates": [[2,1.5],[10,1.5],[18,1.5]]}},
  {"type": "Feature", "properties": {"kind": "lane", "id": "B"},
   "geometry": {"type": "LineString", "coordinates": [[18,4.5],[10,4.5],[2,4.5]]}},
  {"type": "Feature", "properties": {"kind": "obstacle", "id": "pillar"},
   "geometry": {"type": "Polygon", "coordinates": [[[9,2.5],[11,2.5],[11,3.5],[9,3.5],[9,2.5]]]}})";

/// Writes <name>.yaml + <name>.geojson; `extra` is appended to the features.
std::string write_map(const std::string& name, const std::string& extra = "") {
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  write((dir / "map.yaml").string(),
        "laneplan_map: 1\nname: " + name + "\nsemantic: " + name + ".geojson\n");
  write((dir / (name + ".geojson")).string(),
        std::string(R"({"type": "FeatureCollection", "features": [)") + kTinyFeatures + extra +
            "]}\n");
  return (dir / "map.yaml").string();
}

const std::string& tiny() {
  static const std::string path = write_map("tiny");
  return path;
}

const std::string& bad_map() {
  // Feature 4 has a kind no map format knows.
  static const std::string path = write_map("bad", R"(,
  {"type": "Feature", "properties": {"kind": "road", "id": "R9"},
   "geometry": {"type": "LineString", "coordinates": [[2,3],[18,3]]}})");
  return path;
}

json parse(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "):\n" << text.substr(0, 500);
    return json();
  }
}

// --- plan ----------------------------------------------------------------------------

TEST(CliPlan, GoodQueryPrintsTheJsonContract) {
  const CliRun r = laneplan("plan " + q(tiny()) + " --start 3,1 --goal 16,1");
  ASSERT_EQ(r.code, 0) << describe(r);
  const json j = parse(r.out);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.size(), 13u);
  EXPECT_EQ(j["status"], "ok");
  // Every part driven, in order, with its length: the cuts (0.5 m each) and the two
  // pieces of lane A (7 m of the first from the start's foot, 6 m of the second).
  EXPECT_EQ(j["route"], json::parse(R"([{"off_lane": "start_access", "length": 0.5},
                                        {"lane": "A", "piece": 0, "length": 7.0},
                                        {"lane": "A", "piece": 1, "length": 6.0},
                                        {"off_lane": "goal_access", "length": 0.5}])"));
  EXPECT_EQ(j["legs"].size(), 1u);
  EXPECT_TRUE(j["curvature"]["max"].is_number());
  EXPECT_EQ(j["case"], "case1");
  // Case 1: the cost is the length (no grid part).
  EXPECT_NEAR(j["cost"].get<double>(), 14.0, 1e-6);
  EXPECT_TRUE(j["message"].is_string());
  // p_s -> cut (0.5) -> lane A (13) -> cut (0.5) -> p_g
  EXPECT_NEAR(j["length"].get<double>(), 14.0, 1e-6);
  EXPECT_NEAR(j["metrics"]["length"].get<double>(), j["length"].get<double>(), 0.05);
  EXPECT_TRUE(j["metrics"]["d_e"].is_number());
  EXPECT_TRUE(j["metrics"]["theta_e"].is_number());
  EXPECT_EQ(j["time_us"]["runs"], 1);
  const json& path = j["path"];
  ASSERT_GE(path.size(), 100u);  // 14 m at 0.1 m
  EXPECT_NEAR(path.front()[0].get<double>(), 3.0, 1e-6);
  EXPECT_NEAR(path.front()[1].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(path.back()[0].get<double>(), 16.0, 1e-6);
  EXPECT_NEAR(path.back()[1].get<double>(), 1.0, 1e-6);
  for (const json& p : path) ASSERT_EQ(p.size(), 3u);
}

TEST(Cli, VersionPrintsTheProjectVersion) {
  const CliRun r = laneplan("--version");
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(r.out, std::string("laneplan ") + laneplan::kVersion + "\n");
}

// The demo garage trip that the projection-only rule sends round a block.
TEST(CliPlan, ReverseMappingAndCutRadiusOptions) {
  const std::string garage = std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml";
  const std::string query = "plan " + q(garage) + " --start 8.682,125.345 --goal 32.204,121.194";
  const CliRun paper = laneplan(query);
  ASSERT_EQ(paper.code, 0) << describe(paper);
  EXPECT_NEAR(parse(paper.out)["length"].get<double>(), 30.40, 0.01);
  const CliRun projection = laneplan(query + " --reverse-mapping projection_only");
  ASSERT_EQ(projection.code, 0) << describe(projection);
  EXPECT_NEAR(parse(projection.out)["length"].get<double>(), 144.06, 0.01);
  const CliRun radius = laneplan(query + " --cut-radius 8");
  ASSERT_EQ(radius.code, 0) << describe(radius);
  EXPECT_LE(parse(radius.out)["length"].get<double>(), 30.40 + 0.01);
  EXPECT_EQ(laneplan(query + " --cut-radius -1").code, 2);
  EXPECT_EQ(laneplan(query + " --reverse-mapping sideways").code, 2);
  // One word per value, the to_string word: the old short words are gone.
  EXPECT_EQ(laneplan(query + " --reverse-mapping paper").code, 2);
  EXPECT_EQ(laneplan(query + " --reverse-mapping projection").code, 2);
  const CliRun rules = laneplan(query + " --reverse-mapping paper_rules");
  ASSERT_EQ(rules.code, 0) << describe(rules);
  EXPECT_EQ(parse(rules.out)["length"], parse(paper.out)["length"]);
}

// Every PlannerOptions field has a flag (planner_option_specs()): --spacing and
// --mode, say, which only Python and C++ could set before.
TEST(CliPlan, EveryPlannerOptionHasAFlag) {
  const std::string query = "plan " + q(tiny()) + " --start 3,1 --goal 16,1";
  const CliRun fine = laneplan(query);
  ASSERT_EQ(fine.code, 0) << describe(fine);
  const CliRun coarse = laneplan(query + " --spacing 0.5 --mode brute_force --widen-lanes 2");
  ASSERT_EQ(coarse.code, 0) << describe(coarse);
  const json jf = parse(fine.out);
  const json jc = parse(coarse.out);
  EXPECT_LT(jc["path"].size(), jf["path"].size());
  EXPECT_NEAR(jc["cost"].get<double>(), jf["cost"].get<double>(), 1e-9);
  for (const char* bad :
       {"--spacing 0", "--spacing 1e-4", "--spacing x", "--widen-lanes 0", "--widen-lanes 2.5",
        "--mode dijkstra", "--smooth-pull 0", "--tie-tolerance 2", "--on-lane-tolerance -0.1"}) {
    const CliRun r = laneplan(query + " " + bad);
    EXPECT_EQ(r.code, 2) << bad << "\n" << describe(r);
    EXPECT_EQ(r.err.rfind("laneplan: ", 0), 0u) << bad << "\n" << describe(r);
  }
  const CliRun small = laneplan(query + " --spacing 0.0005");
  EXPECT_NE(small.err.find("planner option spacing = 0.0005 is out of range [0.001, 100] m"),
            std::string::npos)
      << describe(small);
  const std::string help = laneplan("plan --help").out;
  for (const char* flag : {"--mode", "--spacing", "--tie-tolerance", "--widen-lanes",
                           "--reverse-mapping", "--cut-radius", "--on-lane-tolerance",
                           "--intersection-mode", "--no-line-of-sight", "--no-fallback", "--smooth",
                           "--smooth-max-offset", "--smooth-max-heading", "--smooth-pull"}) {
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
    EXPECT_NE(laneplan("batch --help").out.find(flag), std::string::npos) << flag;
  }
}

TEST(CliPlan, RequestOptionsViaCloseBlockSmooth) {
  const std::string query = "plan " + q(tiny()) + " --start 3,1 --goal 16,1";
  // Via (12, 1): two legs, the joint on the via-point.
  const CliRun via = laneplan(query + " --via 12,1");
  ASSERT_EQ(via.code, 0) << describe(via);
  const json jv = parse(via.out);
  ASSERT_EQ(jv["legs"].size(), 2u);
  const json& joint = jv["path"][jv["legs"][1]["first_point"].get<std::size_t>()];
  EXPECT_EQ(joint[0].get<double>(), 12.0);
  EXPECT_EQ(joint[1].get<double>(), 1.0);
  EXPECT_NEAR(jv["cost"].get<double>(),
              jv["legs"][0]["cost"].get<double>() + jv["legs"][1]["cost"].get<double>(), 1e-9);
  // Lane A closed for this query: no road path east.
  const CliRun closed = laneplan(query + " --close A --no-fallback");
  EXPECT_EQ(closed.code, 1) << describe(closed);
  EXPECT_EQ(parse(closed.out)["status"], "no_path");
  const CliRun unknown = laneplan(query + " --close Z9");
  EXPECT_EQ(unknown.code, 2) << describe(unknown);
  EXPECT_NE(unknown.err.find("\"Z9\""), std::string::npos) << unknown.err;
  // A box on lane A: the fallback goes round it, never within robot_radius.
  const CliRun block = laneplan(query + " --block \"6,1 7,1 7,2 6,2\"");
  ASSERT_EQ(block.code, 0) << describe(block);
  EXPECT_EQ(parse(block.out)["case"], "fallback");
  EXPECT_EQ(laneplan(query + " --block \"6,1 7,1\"").code, 2);
  EXPECT_EQ(laneplan(query + " --block \"6,1 7,1 7,x\"").code, 2);
  const CliRun bowtie = laneplan(query + " --block \"6,1 7,2 7,1 6,2\"");
  EXPECT_EQ(bowtie.code, 2);
  EXPECT_NE(bowtie.err.find("blocked polygon 0"), std::string::npos) << bowtie.err;
  const CliRun outside = laneplan(query + " --via 50,50");
  EXPECT_EQ(outside.code, 1) << describe(outside);
  EXPECT_EQ(parse(outside.out)["status"], "via_outside_map");
  const CliRun smooth = laneplan(query + " --smooth");
  ASSERT_EQ(smooth.code, 0) << describe(smooth);
  EXPECT_LE(parse(smooth.out)["curvature"]["max"].get<double>(),
            parse(laneplan(query).out)["curvature"]["max"].get<double>() + 1e-12);
}

TEST(CliPlan, RepeatTimesEveryRun) {
  const CliRun r = laneplan("plan " + q(tiny()) + " --start 3,1 --goal 16,1 --repeat 7");
  ASSERT_EQ(r.code, 0) << describe(r);
  const json t = parse(r.out)["time_us"];
  EXPECT_EQ(t["runs"], 7);
  EXPECT_LE(t["min"].get<double>(), t["median"].get<double>());
  EXPECT_LE(t["median"].get<double>(), t["max"].get<double>());
  EXPECT_GT(t["max"].get<double>(), 0.0);
}

TEST(CliPlan, StartInAnObstacleExitsOneWithTheReason) {
  const CliRun r = laneplan("plan " + q(tiny()) + " --start 10,3 --goal 16,1");
  ASSERT_EQ(r.code, 1) << describe(r);
  const json j = parse(r.out);
  EXPECT_EQ(j["status"], "start_in_obstacle");
  EXPECT_TRUE(j["path"].empty());
}

TEST(CliPlan, NegativeCoordinatesAreValuesNotOptions) {
  const CliRun r = laneplan("plan " + q(tiny()) + " --start -30,-4 --goal 16,1");
  ASSERT_EQ(r.code, 1) << describe(r);
  EXPECT_EQ(parse(r.out)["status"], "start_outside_map");
}

TEST(CliPlan, FailureIsReportedInGeojsonAndCsvToo) {
  const CliRun g = laneplan("plan " + q(tiny()) + " --start 10,3 --goal 16,1 --format geojson");
  ASSERT_EQ(g.code, 1) << describe(g);
  EXPECT_EQ(parse(g.out)["features"][0]["properties"]["status"], "start_in_obstacle");
  const CliRun c = laneplan("plan " + q(tiny()) + " --start 10,3 --goal 16,1 --format csv");
  ASSERT_EQ(c.code, 1) << describe(c);
  EXPECT_EQ(c.out, "x,y,theta,lane_id\n");
}

TEST(CliPlan, GeojsonAndCsvFormats) {
  const std::string query = "plan " + q(tiny()) + " --start 3,1 --goal 16,1";
  const CliRun js = laneplan(query);
  ASSERT_EQ(js.code, 0) << describe(js);
  const std::size_t points = parse(js.out)["path"].size();

  const CliRun g = laneplan(query + " --format geojson");
  ASSERT_EQ(g.code, 0) << describe(g);
  const json fc = parse(g.out);
  EXPECT_EQ(fc["type"], "FeatureCollection");
  ASSERT_EQ(fc["features"].size(), 4u);  // path, two cuts, one leg
  EXPECT_EQ(fc["features"][0]["geometry"]["coordinates"].size(), points);
  EXPECT_EQ(fc["features"][3]["properties"]["role"], "leg");
  EXPECT_EQ(fc["features"][0]["properties"]["status"], "ok");
  EXPECT_EQ(fc["features"][1]["properties"]["role"], "start_cut");
  EXPECT_EQ(fc["features"][2]["properties"]["role"], "goal_cut");

  const CliRun c = laneplan(query + " --format csv");
  ASSERT_EQ(c.code, 0) << describe(c);
  std::stringstream rows(c.out);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "x,y,theta,lane_id");
  std::size_t n = 0, on_a = 0;
  while (std::getline(rows, line)) {
    ++n;
    on_a += line.find(",A:") != std::string::npos;
  }
  EXPECT_EQ(n, points);
  EXPECT_GT(on_a, points / 2);  // most of the path runs along lane A
}

TEST(CliPlan, OutputAndSvgFiles) {
  const std::string out = (scratch() / "plan_out.geojson").string();
  const std::string svg = (scratch() / "plan_out.svg").string();
  fs::remove(out);
  fs::remove(svg);
  const CliRun r = laneplan("plan " + q(tiny()) + " --start 3,1 --goal 16,1 --format geojson -o " +
                            q(out) + " --svg " + q(svg));
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(r.out, "");  // -o replaces stdout
  EXPECT_EQ(parse(slurp(out))["type"], "FeatureCollection");
  const std::string drawing = slurp(svg);
  EXPECT_NE(drawing.find("<svg"), std::string::npos);
  EXPECT_NE(drawing.find("viewBox"), std::string::npos);
  EXPECT_NE(drawing.find("id=\"path\""), std::string::npos);
}

TEST(CliPlan, UnwritableOutputExitsTwoNamingTheFile) {
  const std::string bad = (scratch() / "no_such_dir" / "out.json").string();
  for (const char* flag : {"-o", "--svg"}) {
    const CliRun r =
        laneplan("plan " + q(tiny()) + " --start 3,1 --goal 16,1 " + flag + " " + q(bad));
    EXPECT_EQ(r.code, 2) << flag << "\n" << describe(r);
    EXPECT_NE(r.err.find("laneplan: "), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find(bad), std::string::npos) << describe(r);
  }
}

TEST(CliPlan, MissingMapExitsTwoNamingTheFile) {
  const std::string missing = (scratch() / "does_not_exist.yaml").string();
  const CliRun r = laneplan("plan " + q(missing) + " --start 3,1 --goal 16,1");
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_EQ(r.err.rfind("laneplan: ", 0), 0u) << describe(r);
  EXPECT_NE(r.err.find(missing), std::string::npos) << describe(r);
}

TEST(CliPlan, BadMapExitsTwoNamingFileAndFeature) {
  const CliRun r = laneplan("plan " + q(bad_map()) + " --start 3,1 --goal 16,1");
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_NE(r.err.find("bad.geojson"), std::string::npos) << describe(r);
  EXPECT_TRUE(r.err.find("feature 4") != std::string::npos || r.err.find("R9") != std::string::npos)
      << describe(r);
}

TEST(CliPlan, BadStartOrGoalExitsTwo) {
  for (const char* pose : {"1", "1,x", "1,2,3,4", "nan,1", "1,inf", "1,,2", "1,2,", " ", "",
                           "1e999,0", "3;1", "0x1p3,2"}) {
    const CliRun r = laneplan("plan " + q(tiny()) + " --start " + q(pose) + " --goal 16,1");
    EXPECT_EQ(r.code, 2) << pose << "\n" << describe(r);
    EXPECT_NE(r.err.find("--start"), std::string::npos) << pose << "\n" << describe(r);
    const CliRun g = laneplan("plan " + q(tiny()) + " --start 3,1 --goal " + q(pose));
    EXPECT_EQ(g.code, 2) << pose << "\n" << describe(g);
    EXPECT_NE(g.err.find("--goal"), std::string::npos) << pose << "\n" << describe(g);
  }
}

TEST(CliPlan, ThetaIsAccepted) {
  const CliRun r = laneplan("plan " + q(tiny()) + " --start 3,1,1.57 --goal=16,1,-3.1");
  EXPECT_EQ(r.code, 0) << describe(r);
}

TEST(CliPlan, BadOptionsExitTwo) {
  const std::string base = "plan " + q(tiny()) + " --start 3,1 --goal 16,1 ";
  for (const char* extra : {"--format xml", "--repeat 0", "--repeat -3", "--repeat 1000000000",
                            "--repeat many", "--no-such-option", "extra_positional"}) {
    const CliRun r = laneplan(base + extra);
    EXPECT_EQ(r.code, 2) << extra << "\n" << describe(r);
    EXPECT_EQ(r.err.rfind("laneplan: ", 0), 0u) << extra << "\n" << describe(r);
  }
  const CliRun no_goal = laneplan("plan " + q(tiny()) + " --start 3,1");
  EXPECT_EQ(no_goal.code, 2) << describe(no_goal);
  EXPECT_NE(no_goal.err.find("--goal"), std::string::npos) << describe(no_goal);
}

// --- help, subcommands -----------------------------------------------------------------

TEST(CliHelp, EverySubcommandHasHelp) {
  for (const char* cmd : {"--help", "-h", "plan --help", "validate --help", "info --help"}) {
    const CliRun r = laneplan(cmd);
    EXPECT_EQ(r.code, 0) << cmd << "\n" << describe(r);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << "\n" << describe(r);
  }
  EXPECT_NE(laneplan("plan --help").out.find("--start"), std::string::npos);
  EXPECT_NE(laneplan("info --help").out.find("--json"), std::string::npos);
  const CliRun top = laneplan("--help");
  for (const char* sub : {"plan", "validate", "info"}) {
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
  }
}

TEST(CliHelp, NoOrUnknownSubcommandExitsTwo) {
  const CliRun none = laneplan("");
  EXPECT_EQ(none.code, 2) << describe(none);
  EXPECT_NE(none.err.find("plan"), std::string::npos) << describe(none);  // the help
  const CliRun unknown = laneplan("frobnicate");
  EXPECT_EQ(unknown.code, 2) << describe(unknown);
}

// --- validate --------------------------------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CliValidate, GoodMapExitsZeroWithFormattedWarnings) {
  const CliRun r = laneplan("validate " + q(tiny()));
  ASSERT_EQ(r.code, 0) << describe(r);
  const std::vector<std::string> lines = lines_of(r.out);
  // Lanes A and B are dead ends at both ends: at least those four warnings.
  EXPECT_GE(lines.size(), 4u) << describe(r);
  const std::regex form(R"(^.+:(-|[0-9]+(\(.*\))?):(error|warning): .+$)");
  for (const std::string& line : lines) {
    EXPECT_TRUE(std::regex_match(line, form)) << line;
    EXPECT_NE(line.find("tiny.geojson"), std::string::npos) << line;
  }
  EXPECT_EQ(r.err, "0 errors, " + std::to_string(lines.size()) +
                       (lines.size() == 1 ? " warning\n" : " warnings\n"));
}

TEST(CliValidate, BadMapExitsTwoWithAnErrorLine) {
  const CliRun r = laneplan("validate " + q(bad_map()));
  EXPECT_EQ(r.code, 2) << describe(r);
  std::size_t errors = 0;
  bool names_feature = false;
  for (const std::string& line : lines_of(r.out)) {
    if (line.find(":error: ") == std::string::npos) continue;
    ++errors;
    names_feature = names_feature || line.find("bad.geojson:4") != std::string::npos;
  }
  EXPECT_TRUE(names_feature) << describe(r);
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.err, m, std::regex(R"(([0-9]+) errors?, ([0-9]+) warnings?\n)")))
      << describe(r);
  EXPECT_GE(errors, 1u);
  EXPECT_EQ(std::stoul(m[1]), errors);
}

TEST(CliValidate, MissingFileExitsTwo) {
  const std::string missing = (scratch() / "missing.yaml").string();
  const CliRun r = laneplan("validate " + q(missing));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_NE((r.out + r.err).find(missing), std::string::npos) << describe(r);
}

// --- info ------------------------------------------------------------------------------

TEST(CliInfo, TextCountsEverything) {
  const CliRun r = laneplan("info " + q(tiny()));
  ASSERT_EQ(r.code, 0) << describe(r);
  for (const char* key :
       {"areas:", "passage 1", "obstacle 1", "lane features:   2", "lanes:           4",
        "connections:", "reverse pairs:", "closed lanes:", "blocked lanes:", "build time:",
        "bounds:", "static layer:", "peak memory:"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  }
}

TEST(CliInfo, JsonHasTheSameFigures) {
  const CliRun r = laneplan("info " + q(tiny()) + " --json");
  ASSERT_EQ(r.code, 0) << describe(r);
  const json j = parse(r.out);
  EXPECT_EQ(j["areas"]["passage"], 1);
  EXPECT_EQ(j["areas"]["obstacle"], 1);
  EXPECT_EQ(j["areas"]["total"], 2);
  EXPECT_EQ(j["lane_features"], 2);
  EXPECT_EQ(j["lanes"], 4);
  // A:0 -> A:1 and B:0 -> B:1 at least.
  EXPECT_GE(j["connections"].get<int>(), 2);
  EXPECT_GE(j["reverse_pairs"].get<int>(), 1);
  EXPECT_EQ(j["closed_lanes"], 0);
  EXPECT_EQ(j["blocked_lanes"], 0);
  EXPECT_GE(j["build_ms"].get<double>(), 0.0);
  EXPECT_LE(j["bounds"]["min_x"].get<double>(), 0.0);
  EXPECT_GE(j["bounds"]["max_x"].get<double>(), 20.0);
  EXPECT_GT(j["grid"]["width"].get<int>(), 0);
  EXPECT_GT(j["peak_memory_mb"].get<double>(), 0.0);
}

TEST(CliInfo, BadMapExitsTwo) {
  const CliRun r = laneplan("info " + q(bad_map()));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_NE(r.err.find("bad.geojson"), std::string::npos) << describe(r);
}

// --- the demo garage -------------------------------------------------------------------

const std::string kGarageGeojson = std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.geojson";

using Ring = std::vector<std::pair<double, double>>;

bool in_ring(const Ring& ring, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto [xi, yi] = ring[i];
    const auto [xj, yj] = ring[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

/// Even-odd over every ring of every polygon of the feature.
bool in_feature(const json& geometry, double x, double y) {
  std::vector<json> polygons;
  if (geometry["type"] == "Polygon") polygons.push_back(geometry["coordinates"]);
  if (geometry["type"] == "MultiPolygon") {
    for (const json& p : geometry["coordinates"]) polygons.push_back(p);
  }
  bool in = false;
  for (const json& polygon : polygons) {
    for (const json& ring_json : polygon) {
      Ring ring;
      for (const json& c : ring_json) ring.push_back({c[0].get<double>(), c[1].get<double>()});
      if (in_ring(ring, x, y)) in = !in;
    }
  }
  return in;
}

// Start and goal for a Case 1 query: midpoints of lane pieces that lie in a
// passage and in no other area, the first and the last such in the file (far
// apart in a garage). Read from the file so the test follows the generator.
bool passage_points(std::pair<double, double>& start, std::pair<double, double>& goal) {
  const json fc = json::parse(slurp(kGarageGeojson));
  std::vector<std::pair<double, double>> candidates;
  for (const json& lane : fc["features"]) {
    if (lane["properties"].value("kind", "") != "lane") continue;
    const json& c = lane["geometry"]["coordinates"];
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      const double x = 0.5 * (c[i][0].get<double>() + c[i + 1][0].get<double>());
      const double y = 0.5 * (c[i][1].get<double>() + c[i + 1][1].get<double>());
      bool passage = false, other = false;
      for (const json& f : fc["features"]) {
        const std::string kind = f["properties"].value("kind", "");
        if (kind == "lane" || !in_feature(f["geometry"], x, y)) continue;
        (kind == "passage" ? passage : other) = true;
      }
      if (passage && !other) candidates.push_back({x, y});
    }
  }
  if (candidates.size() < 2) return false;
  start = candidates.front();
  goal = candidates.back();
  return true;
}

std::string pose(const std::pair<double, double>& p) {
  return std::to_string(p.first) + "," + std::to_string(p.second);
}

TEST(CliGarage, PlansAcrossTheGarageAndDrawsIt) {
  if (!fs::exists(kDemoGarage) || !fs::exists(kGarageGeojson)) GTEST_SKIP() << "no " << kDemoGarage;
  std::pair<double, double> start, goal;
  ASSERT_TRUE(passage_points(start, goal));
  const std::string svg = (scratch() / "garage.svg").string();
  const CliRun r = laneplan("plan " + q(kDemoGarage) + " --start " + pose(start) + " --goal " +
                            pose(goal) + " --repeat 5 --svg " + q(svg));
  ASSERT_EQ(r.code, 0) << describe(r);
  const json j = parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["case"], "case1");
  const double straight = std::hypot(goal.first - start.first, goal.second - start.second);
  EXPECT_GE(j["length"].get<double>(), straight - 1e-6);
  EXPECT_EQ(j["time_us"]["runs"], 5);
  EXPECT_LT(j["metrics"]["d_e"].get<double>(), 0.5);  // it follows the lanes
  const auto size = fs::file_size(svg);
  EXPECT_GT(size, 10000u);
  EXPECT_LT(size, 5u * 1024 * 1024) << "the SVG should stay a few MB at most";
}

// A point near the middle of each intersection, read from the file.
std::vector<std::pair<double, double>> intersection_points() {
  const json fc = json::parse(slurp(kGarageGeojson));
  std::vector<std::pair<double, double>> out;
  for (const json& f : fc["features"]) {
    if (f["properties"].value("kind", "") != "intersection") continue;
    const json& ring = f["geometry"]["type"] == "Polygon" ? f["geometry"]["coordinates"][0]
                                                          : f["geometry"]["coordinates"][0][0];
    double x = 0, y = 0;
    for (const json& c : ring) {
      x += c[0].get<double>();
      y += c[1].get<double>();
    }
    out.push_back({x / ring.size() + 0.4, y / ring.size() + 0.3});
  }
  return out;
}

TEST(CliGarage, EveryCombinationPlansFromTheCli) {
  if (!fs::exists(kDemoGarage) || !fs::exists(kGarageGeojson)) GTEST_SKIP() << "no " << kDemoGarage;
  std::pair<double, double> start, goal;
  ASSERT_TRUE(passage_points(start, goal));
  const auto inter = intersection_points();
  ASSERT_GE(inter.size(), 2u);
  const std::pair<double, double> near{inter.front().first + 1.2, inter.front().second - 1.5};
  const struct {
    std::pair<double, double> s, g;
    const char* want;
  } queries[] = {
      {inter.front(), inter.back(), "case2"},
      {start, inter.back(), "passage_to_intersection"},
      {inter.front(), goal, "intersection_to_passage"},
      {inter.front(), near, "same_intersection"},
  };
  for (const auto& qy : queries) {
    for (const char* mode : {"exact", "piecewise"}) {
      const CliRun r = laneplan("plan " + q(kDemoGarage) + " --start " + pose(qy.s) + " --goal " +
                                pose(qy.g) + " --intersection-mode " + mode);
      ASSERT_EQ(r.code, 0) << describe(r);
      const json j = parse(r.out);
      EXPECT_EQ(j["case"], qy.want) << mode;
      EXPECT_GE(j["cost"].get<double>(), j["length"].get<double>() - 1e-6);
      EXPECT_LT(j["metrics"]["d_e"].get<double>(), 1.0) << qy.want;
    }
  }
  const CliRun bad = laneplan("plan " + q(kDemoGarage) + " --start " + pose(start) + " --goal " +
                              pose(goal) + " --intersection-mode best");
  EXPECT_EQ(bad.code, 2) << describe(bad);
}

TEST(CliGarage, ValidateAndInfo) {
  if (!fs::exists(kDemoGarage)) GTEST_SKIP() << "no " << kDemoGarage;
  const CliRun v = laneplan("validate " + q(kDemoGarage));
  EXPECT_EQ(v.code, 0) << describe(v);
  const CliRun i = laneplan("info " + q(kDemoGarage) + " --json");
  ASSERT_EQ(i.code, 0) << describe(i);
  const json j = parse(i.out);
  EXPECT_GE(j["areas"]["intersection"].get<int>(), 6);
  EXPECT_GT(j["lanes"].get<int>(), 0);
  // The 64 MB target is measured by ci/bench (README), not asserted here: sanitizer
  // builds run this test too and roughly double the resident memory.
  EXPECT_GT(j["peak_memory_mb"].get<double>(), 0.0);
}

}  // namespace
