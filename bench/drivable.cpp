// The drivable reference line (PlannerOptions::min_turn_radius), measured and
// pictured (docs/planning.md, "Drivable reference line"; docs/performance.md).
//
//   build/release/bench/drivable [--queries N] [--radius R] [--seed S] [--intersections 1]
//
// Measure: N random demo-garage queries (passages and parking areas; with
// --intersections 1 inside intersections too), each start and goal with a random
// heading, planned with the headings met by turns in place (radius 0) and with
// the radius. Prints a Markdown table: the share of plans with no warning and
// the share whose discrete curvature (PlanResult::curvature; the tests check it
// with their own geometry) is within 1/R + 1 %; the
// length over the plan without the radius (median, p99); the time per query
// (median, p90) of both; the paper's d_e and theta_e (compute_metrics), median,
// and those of the Tables' fixed queries (data/experiments/*.csv).
// The picture is smooth_picture's (--radius R: docs/drivable_demo.svg).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"

namespace {

using laneplan::PlanRequest;
using laneplan::PlanResult;
constexpr double kPi = 3.14159265358979323846;

struct Args {
  std::size_t queries = 1000;
  double radius = 0.5;
  std::uint64_t seed = 20261221;
  bool intersections = false;  ///< draw the points inside intersections too
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--queries") {
      a.queries = std::strtoull(v, nullptr, 10);
    } else if (k == "--radius") {
      a.radius = std::strtod(v, nullptr);
    } else if (k == "--seed") {
      a.seed = std::strtoull(v, nullptr, 10);
    } else if (k == "--intersections") {
      a.intersections = std::strcmp(v, "1") == 0;
    } else {
      return false;
    }
  }
  return argc % 2 == 1 && a.radius > 0;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

laneplan::PlannerOptions with_radius(double r) {
  laneplan::PlannerOptions o;
  o.min_turn_radius = r;
  return o;
}

struct Row {
  std::vector<double> over, us_raw, us_drv, de, te, de_raw, te_raw;
  std::size_t planned = 0, clean = 0, bounded = 0, other_cut = 0;
};

void measure_one(const std::shared_ptr<const laneplan::Map>& map, const laneplan::Planner& raw,
                 const laneplan::Planner& drv, const PlanRequest& q, double radius, Row& row) {
  const PlanResult a = raw.plan(q);
  const PlanResult b = drv.plan(q);
  if (!a.ok() || !b.ok()) return;
  ++row.planned;
  row.clean += b.warnings.empty() ? 1 : 0;
  row.other_cut += a.start_cut != b.start_cut || a.goal_cut != b.goal_cut ? 1 : 0;
  for (const laneplan::PlanWarning& w : b.warnings)  // where and why, to look at
    std::fprintf(stderr, "warning: start %.3f,%.3f,%.4f goal %.3f,%.3f,%.4f: %s\n", q.start.x,
                 q.start.y, q.start.theta, q.goal.x, q.goal.y, q.goal.theta, w.message.c_str());
  row.bounded += b.curvature.max <= 1.01 / radius ? 1 : 0;
  row.over.push_back(100.0 * (b.length / std::max(a.length, 1e-12) - 1.0));
  row.us_raw.push_back(a.timing.total_us);
  row.us_drv.push_back(b.timing.total_us);
  const laneplan::PathMetrics ma = laneplan::compute_metrics(*map, a.path);
  const laneplan::PathMetrics mb = laneplan::compute_metrics(*map, b.path);
  row.de_raw.push_back(ma.d_e);
  row.te_raw.push_back(ma.theta_e);
  row.de.push_back(mb.d_e);
  row.te.push_back(mb.theta_e);
}

PlanRequest request(laneplan::Point2 s, double ts, laneplan::Point2 g, double tg) {
  PlanRequest q;
  q.start = {s.x, s.y, ts};
  q.goal = {g.x, g.y, tg};
  q.start_heading = q.goal_heading = true;
  return q;
}

/// The fixed queries of data/experiments/*.csv (name, start x y theta, goal x y theta).
std::vector<std::pair<std::string, PlanRequest>> fixed_queries() {
  std::vector<std::pair<std::string, PlanRequest>> out;
  for (const char* f : {"experiment1.csv", "experiment2.csv"}) {
    std::ifstream in(std::string(LANEPLAN_SOURCE_DIR) + "/data/experiments/" + f);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      char name[128];
      double v[6];
      if (std::sscanf(line.c_str(), "%127[^,],%lf,%lf,%lf,%lf,%lf,%lf", name, &v[0], &v[1], &v[2],
                      &v[3], &v[4], &v[5]) == 7)
        out.emplace_back(name, request({v[0], v[1]}, v[2], {v[3], v[4]}, v[5]));
    }
  }
  return out;
}

void turn_weights(const std::shared_ptr<const laneplan::Map>& map,
                  const std::vector<laneplan::Point2>& pts, std::uint64_t seed);

int measure(const std::shared_ptr<const laneplan::Map>& map, const Args& a) {
  const laneplan::Planner raw(map), drv(map, with_radius(a.radius));
  laneplan::SampleOptions where;
  where.intersections = a.intersections;
  const auto pts = laneplan::sample_free_points(*map, 2 * a.queries, a.seed, where);
  std::mt19937_64 rng(a.seed);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  Row row;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const double ts = heading(rng), tg = heading(rng);
    measure_one(map, raw, drv, request(pts[i], ts, pts[i + 1], tg), a.radius, row);
  }
  const double n = static_cast<double>(std::max<std::size_t>(row.planned, 1));
  std::printf("%zu random demo queries%s, random headings, R = %.3g m (seed %llu): %zu planned\n\n",
              a.queries, a.intersections ? " (intersections too)" : "", a.radius,
              static_cast<unsigned long long>(a.seed), row.planned);
  std::printf("| figure | value |\n|---|---|\n");
  std::printf("| no warning | %.1f %% |\n", 100.0 * static_cast<double>(row.clean) / n);
  std::printf("| curvature within 1/R + 1 %% | %.1f %% |\n", 100.0 * row.bounded / n);
  std::printf("| another cut chosen than without R | %.1f %% |\n", 100.0 * row.other_cut / n);
  std::printf("| length over the plan without R, median / p99 | %.2f %% / %.2f %% |\n",
              quantile(row.over, 0.5), quantile(row.over, 0.99));
  std::printf("| time per query without R, median / p90 | %.0f / %.0f us |\n",
              quantile(row.us_raw, 0.5), quantile(row.us_raw, 0.9));
  std::printf("| time per query with R, median / p90 | %.0f / %.0f us |\n",
              quantile(row.us_drv, 0.5), quantile(row.us_drv, 0.9));
  std::printf("| d_e without / with R, median | %.3f / %.3f m |\n", quantile(row.de_raw, 0.5),
              quantile(row.de, 0.5));
  std::printf("| theta_e without / with R, median | %.3f / %.3f rad |\n\n",
              quantile(row.te_raw, 0.5), quantile(row.te, 0.5));
  std::printf("| fixed query | l | d_e | theta_e | l with R | d_e with R | theta_e with R |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [name, q] : fixed_queries()) {
    const PlanResult r0 = raw.plan(q), r1 = drv.plan(q);
    const auto m0 = laneplan::compute_metrics(*map, r0.path);
    const auto m1 = laneplan::compute_metrics(*map, r1.path);
    std::printf("| %s | %.2f | %.3f | %.3f | %.2f | %.3f | %.3f |\n", name.c_str(), m0.length,
                m0.d_e, m0.theta_e, m1.length, m1.d_e, m1.theta_e);
  }
  turn_weights(map, pts, a.seed);
  return 0;
}

/// Without the radius: what turn_weight does to the turns in place, the length
/// and the cuts chosen, on the same random queries and the fixed ones.
void turn_weights(const std::shared_ptr<const laneplan::Map>& map,
                  const std::vector<laneplan::Point2>& pts, std::uint64_t seed) {
  std::printf(
      "\n| turn_weight (m/rad) | turns, median | length over w = 0, median / p99 | "
      "other cut chosen | fixed queries: l, d_e, theta_e, turns |\n|---|---|---|---|---|\n");
  const laneplan::Planner zero(map);
  for (const double w : {0.0, 0.5, 1.0, 2.0}) {
    laneplan::PlannerOptions o;
    o.turn_weight = w;
    const laneplan::Planner p(map, o);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> heading(-kPi, kPi);
    std::vector<double> turns, over;
    std::size_t changed = 0;
    for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
      const double ts = heading(rng), tg = heading(rng);
      const PlanRequest q = request(pts[i], ts, pts[i + 1], tg);
      const PlanResult r = p.plan(q), r0 = zero.plan(q);
      if (!r.ok() || !r0.ok()) continue;
      turns.push_back(std::abs(r.turn_in_place.start) + std::abs(r.turn_in_place.goal));
      over.push_back(100.0 * (r.length / std::max(r0.length, 1e-12) - 1.0));
      changed += r.start_cut != r0.start_cut || r.goal_cut != r0.goal_cut ? 1 : 0;
    }
    std::string fixed;
    for (const auto& [name, q] : fixed_queries()) {
      const PlanResult r = p.plan(q);
      const auto m = laneplan::compute_metrics(*map, r.path);
      char cell[160];
      std::snprintf(cell, sizeof cell, "%s%.2f, %.3f, %.3f, %.2f", fixed.empty() ? "" : "; ",
                    m.length, m.d_e, m.theta_e,
                    std::abs(r.turn_in_place.start) + std::abs(r.turn_in_place.goal));
      fixed += cell;
    }
    std::printf("| %.1f | %.3f rad | %.2f %% / %.2f %% | %.1f %% | %s |\n", w, quantile(turns, 0.5),
                quantile(over, 0.5), quantile(over, 0.99),
                100.0 * static_cast<double>(changed) /
                    static_cast<double>(std::max<std::size_t>(turns.size(), 1)),
                fixed.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::fprintf(stderr,
                 "usage: drivable [--queries N] [--radius R] [--seed S] [--intersections 1]\n");
    return 2;
  }
  const auto map = laneplan::Map::build(
      laneplan::io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  return measure(map, a);
}
