// detour: how much longer a Case 1 plan is than the free-space shortest path
// between the same points, for each way of mapping a start or goal onto the lanes.
//
//   detour [--map MAP.yaml] [--starts N] [--goals M] [--seed S] [--out DIR]
//
// Queries: N random starts x M random goals (sample_free_points: passages and parking
// areas, StaticCell::kFree static-layer cells), every pair with start != goal, so N x M queries
// (10^4 by default). The reference is the free-space shortest path: one full grid
// Dijkstra a start on the static layer (8-connected, StaticCell::kFree cells, no corner cutting:
// the "dijkstra" baseline's grid), read at every goal, plus the straight bits from the
// points to their cell centres. A grid path is at most ~8 % longer than the true
// free-space path, so a ratio slightly below 1 is possible.
//
// Variants: the paper's rules on every lane of Psi (the default), the projection-only
// rule for reverse lanes, and cut_radius 4 m and 8 m. For each: ratio p50/p90/p99/max,
// mean length, and the statuses. With --out DIR: detour.md, detour.csv (every query,
// every variant) and detour_worst.svg (the five worst queries of the default, drawn on
// the map with their free-space reference).
//
// Exit codes: 0 done, 2 bad arguments or a file that cannot be read or written.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "baselines/grid_dijkstra.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/planner.hpp"

namespace {

namespace bl = laneplan::baselines;
using laneplan::Point2;
using laneplan::Pose2;

struct Args {
  std::string map = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";
  int starts = 100;
  int goals = 100;
  std::uint64_t seed = 20261214;
  std::string out;
};

struct Variant {
  std::string name;
  laneplan::PlannerOptions options;
};

std::vector<Variant> variants() {
  std::vector<Variant> v(4);
  v[0].name = "paper_rules";
  v[1].name = "projection_only";
  v[1].options.reverse_mapping = laneplan::ReverseMapping::kProjectionOnly;
  v[2].name = "cut_radius_4";
  v[2].options.cut_radius = 4.0;
  v[3].name = "cut_radius_8";
  v[3].options.cut_radius = 8.0;
  return v;
}

struct Query {
  Point2 s, g;
  double reference = 0.0;  ///< free-space shortest path, metres; +inf if none
};

/// One free-space field per start, read at every goal.
std::vector<Query> make_queries(const laneplan::Map& map, const Args& a) {
  const auto starts = laneplan::sample_free_points(map, a.starts, a.seed);
  const auto goals = laneplan::sample_free_points(map, a.goals, a.seed + 1);
  bl::GridSearch grid(map);
  std::vector<Query> out;
  for (const Point2& s : starts) {
    const std::int64_t cs = grid.cell_of(s);
    grid.run(cs, -1);
    const Point2 cc = grid.centre(cs);
    for (const Point2& g : goals) {
      if (s.x == g.x && s.y == g.y) continue;
      const std::int64_t cg = grid.cell_of(g);
      const Point2 gc = grid.centre(cg);
      Query q{
          s, g,
          std::hypot(s.x - cc.x, s.y - cc.y) + grid.cost(cg) + std::hypot(g.x - gc.x, g.y - gc.y)};
      if (cs == cg) q.reference = std::hypot(s.x - g.x, s.y - g.y);
      out.push_back(q);
    }
  }
  return out;
}

/// Quantiles of the ratios of a set of queries.
struct Ratios {
  std::size_t n = 0;
  double p50 = 0, p90 = 0, p99 = 0, max = 0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

Ratios ratios_of(const std::vector<double>& v) {
  Ratios r;
  r.n = v.size();
  r.p50 = quantile(v, 0.5);
  r.p90 = quantile(v, 0.9);
  r.p99 = quantile(v, 0.99);
  r.max = v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
  return r;
}

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

struct Outcome {
  double length = std::nan("");
  double ratio = std::nan("");
  std::string status;
  std::string plan_case;
};

/// Trips at least this long in free space form the second table: below it the
/// cuts to and from the lanes dominate any ratio. Unit: metres.
constexpr double kLongTrip = 10.0;

struct Summary {
  std::string name;
  std::vector<Outcome> outcomes;
  Ratios all, longer;
  double mean_length = 0;
  int ok = 0, fallback = 0, failed = 0, above_1_5 = 0, above_2 = 0;
  double seconds = 0;
};

Summary run_variant(const std::shared_ptr<const laneplan::Map>& map, const Variant& v,
                    const std::vector<Query>& queries) {
  Summary s;
  s.name = v.name;
  const laneplan::Planner planner(map, v.options);
  std::vector<double> ratios, long_ratios;
  double total = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Query& q : queries) {
    Outcome o;
    laneplan::PlanResult r = planner.plan({q.s.x, q.s.y, 0}, {q.g.x, q.g.y, 0});
    o.status = laneplan::to_string(r.status);
    o.plan_case = laneplan::to_string(r.plan_case);
    if (r.ok()) {
      ++s.ok;
      if (r.plan_case == laneplan::PlanCase::kFallback) ++s.fallback;
      o.length = r.length;
      total += r.length;
      if (std::isfinite(q.reference) && q.reference > 0) {
        o.ratio = r.length / q.reference;
        ratios.push_back(o.ratio);
        if (q.reference >= kLongTrip) long_ratios.push_back(o.ratio);
        s.above_1_5 += o.ratio > 1.5;
        s.above_2 += o.ratio > 2.0;
      }
    } else {
      ++s.failed;
    }
    s.outcomes.push_back(std::move(o));
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.all = ratios_of(ratios);
  s.longer = ratios_of(long_ratios);
  s.mean_length = s.ok ? total / s.ok : std::nan("");
  return s;
}

std::string table(const std::vector<Summary>& sums, std::size_t n) {
  std::ostringstream t;
  t << "| mapping | p50 | p90 | p99 | max | > 1.5x | > 2x | mean length (m) | ok | of "
       "them fallback | failed | plan time, all queries (s) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Summary& s : sums)
    t << "| " << s.name << " | " << num(s.all.p50, 3) << " | " << num(s.all.p90, 3) << " | "
      << num(s.all.p99, 3) << " | " << num(s.all.max, 3) << " | " << s.above_1_5 << " | "
      << s.above_2 << " | " << num(s.mean_length, 2) << " | " << s.ok << " / " << n << " | "
      << s.fallback << " | " << s.failed << " | " << num(s.seconds, 2) << " |\n";
  t << "\nTrips of " << kLongTrip << " m or more in free space (" << sums.front().longer.n
    << " queries):\n\n| mapping | p50 | p90 | p99 | max |\n|---|---|---|---|---|\n";
  for (const Summary& s : sums)
    t << "| " << s.name << " | " << num(s.longer.p50, 3) << " | " << num(s.longer.p90, 3) << " | "
      << num(s.longer.p99, 3) << " | " << num(s.longer.max, 3) << " |\n";
  return t.str();
}

/// The indices of the k largest ratios of the summary.
std::vector<std::size_t> worst(const Summary& s, std::size_t k) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < s.outcomes.size(); ++i)
    if (std::isfinite(s.outcomes[i].ratio)) idx.push_back(i);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return s.outcomes[a].ratio != s.outcomes[b].ratio ? s.outcomes[a].ratio > s.outcomes[b].ratio
                                                      : a < b;
  });
  if (idx.size() > k) idx.resize(k);
  return idx;
}

/// The map by laneplan's own writer, with the worst paths drawn over it in the
/// writer's frame (src/output/svg.cpp: x = mx - min_x + margin, y = vh - margin -
/// (my - min_y), the margin 1 % of the larger side, >= 1 m).
std::string worst_svg(const std::shared_ptr<const laneplan::Map>& map, const Summary& s,
                      const std::vector<std::size_t>& idx, const std::vector<Query>& queries) {
  laneplan::SvgOptions options;
  options.scale = 8.0;
  std::string svg = laneplan::render_svg(*map, nullptr, options);
  double vw = 0, vh = 0;
  const std::size_t vb = svg.find("viewBox=\"");
  const std::size_t close = svg.rfind("</svg>");
  if (vb == std::string::npos || close == std::string::npos ||
      std::sscanf(svg.c_str() + vb, "viewBox=\"0 0 %lf %lf\"", &vw, &vh) != 2)
    throw std::runtime_error("unexpected output of laneplan::render_svg");
  const laneplan::Bounds2 b = map->bounds();
  const double margin = std::max(1.0, 0.01 * std::max(b.max_x - b.min_x, b.max_y - b.min_y));
  auto fx = [&](double x) { return x - b.min_x + margin; };
  auto fy = [&](double y) { return vh - margin - (y - b.min_y); };
  auto pt = [&](double x, double y) { return num(fx(x), 3) + "," + num(fy(y), 3); };
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::string g = "<g id=\"worst\" fill=\"none\" stroke-width=\"0.35\">\n";
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const Outcome& o = s.outcomes[idx[k]];
    const Query& q = queries[idx[k]];
    std::string d;
    // Planned again: keeping 10^4 paths would cost the timed loop their memory.
    const laneplan::PlanResult r =
        laneplan::Planner(map).plan({q.s.x, q.s.y, 0}, {q.g.x, q.g.y, 0});
    for (const laneplan::PathPoint& p : r.path) d += (d.empty() ? "M" : " L") + pt(p.x, p.y);
    g += "<path stroke=\"" + std::string(colours[k % 5]) + "\" d=\"" + d + "\"><title>#" +
         std::to_string(k + 1) + ": ratio " + num(o.ratio, 2) + ", " + num(o.length, 1) + " m vs " +
         num(q.reference, 1) + " m</title></path>\n";
    const std::string c = colours[k % 5];
    g += "<circle cx=\"" + num(fx(q.s.x), 2) + "\" cy=\"" + num(fy(q.s.y), 2) +
         "\" r=\"0.8\" fill=\"" + c + "\"/>\n";
    g += "<text x=\"" + num(fx(q.s.x) + 1, 2) + "\" y=\"" + num(fy(q.s.y) - 1, 2) +
         "\" font-size=\"3\" fill=\"" + c + "\">" + std::to_string(k + 1) + "</text>\n";
    g += "<rect x=\"" + num(fx(q.g.x) - 0.8, 2) + "\" y=\"" + num(fy(q.g.y) - 0.8, 2) +
         "\" width=\"1.6\" height=\"1.6\" fill=\"" + c + "\"/>\n";
  }
  g += "</g>\n";
  svg.insert(close, g);
  return svg;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

int run(const Args& a) {
  const auto map = laneplan::Map::build(laneplan::io::load_map(a.map));
  const std::vector<Query> queries = make_queries(*map, a);
  std::cout << "detour: " << a.map << ", " << queries.size() << " Case 1 queries (" << a.starts
            << " starts x " << a.goals << " goals, seed " << a.seed << ")\n";
  // One untimed pass first: the first queries on a fresh map pay for caches and
  // buffers that every later variant would get for free.
  const laneplan::Planner warm(map);
  for (const Query& q : queries) warm.plan({q.s.x, q.s.y, 0}, {q.g.x, q.g.y, 0});
  std::vector<Summary> sums;
  const auto vs = variants();
  for (const Variant& v : vs) sums.push_back(run_variant(map, v, queries));
  const std::string md = table(sums, queries.size());
  std::cout << "\nratio = plan length / free-space shortest path (grid Dijkstra, "
            << map->static_layer().frame().resolution << " m cells)\n\n"
            << md;
  const std::vector<std::size_t> w = worst(sums[0], 5);
  std::ostringstream wt;
  wt << "\nThe five worst of paper_rules:\n\n| # | start | goal | ratio | plan (m) | free "
        "space (m) | projection_only (m) | cut_radius_8 (m) |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Query& q = queries[w[k]];
    wt << "| " << k + 1 << " | (" << num(q.s.x, 3) << ", " << num(q.s.y, 3) << ") | ("
       << num(q.g.x, 3) << ", " << num(q.g.y, 3) << ") | " << num(sums[0].outcomes[w[k]].ratio, 2)
       << " | " << num(sums[0].outcomes[w[k]].length, 2) << " | " << num(q.reference, 2) << " | "
       << num(sums[1].outcomes[w[k]].length, 2) << " | " << num(sums[3].outcomes[w[k]].length, 2)
       << " |\n";
  }
  std::cout << wt.str();
  if (a.out.empty()) return 0;
  std::filesystem::create_directories(a.out);
  write_file(a.out + "/detour.md", md + wt.str());
  std::ostringstream csv;
  csv << "sx,sy,gx,gy,free_space";
  for (const Summary& s : sums) csv << "," << s.name << "_status," << s.name << "_length";
  csv << "\n";
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    csv << num(q.s.x, 3) << "," << num(q.s.y, 3) << "," << num(q.g.x, 3) << "," << num(q.g.y, 3)
        << "," << num(q.reference, 3);
    for (const Summary& s : sums)
      csv << "," << s.outcomes[i].status << "," << num(s.outcomes[i].length, 3);
    csv << "\n";
  }
  write_file(a.out + "/detour.csv", csv.str());
  write_file(a.out + "/detour_worst.svg", worst_svg(map, sums[0], w, queries));
  std::cout << "\nwrote " << a.out << "/detour.{md,csv} and detour_worst.svg\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"detour: Case 1 plan length over the free-space shortest path", "detour"};
  app.add_option("--map", a.map, "Map manifest (default: the demo garage)");
  app.add_option("--starts", a.starts, "Random starts (default 100)")->check(CLI::Range(1, 10000));
  app.add_option("--goals", a.goals, "Random goals (default 100)")->check(CLI::Range(1, 10000));
  app.add_option("--seed", a.seed, "Seed of the starts; the goals use seed + 1");
  app.add_option("--out", a.out, "Write detour.md, detour.csv, detour_worst.svg to DIR");
  try {
    app.parse(argc, argv);
    return run(a);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "detour: " << e.what() << "\n";
    return 2;
  }
}
