// Scaling benchmark: generated garages of about 10^2, 10^3, 10^4 and 10^5 lanes
// and a graph-only map of 10^6 (size 4: a generated route graph, as the Nav2
// importer makes it: one lane per edge, corridors as passages, junctions as
// intersections, no occupancy grid). Per size: the build time (and the
// contraction hierarchy's part of it), the peak memory, the Case 1 and Case 2
// query medians with the hierarchy (the default) and without it (kMultiSource,
// what a query with a closure runs), a Case 1 query that closes one lane, and,
// as the floor, a plain Boost.Graph Dijkstra on the same lane graph between the
// same lanes. Every hierarchy answer is checked against the plain search's cost.
//
//   bench_scaling --size S [--queries N]     one size (0..4) in this process: prints
//                                            one CSV row (peak memory is per process)
//   bench_scaling --plot CSV --svg OUT.svg   the log-log plot of a CSV of rows
//   bench_scaling --header                   the CSV header
//
// ci/scaling runs every size in its own process and writes the table and the plot.
// No assertion on time anywhere: the figures are for the README.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "map/contraction_hierarchy.hpp"
#include "map/lane_graph.hpp"
#include "map/map_impl.hpp"

namespace {

using laneplan::GarageSpec;
using laneplan::Map;
using laneplan::Planner;
using laneplan::PlanResult;
using laneplan::Point2;
using laneplan::Pose2;
using Clock = std::chrono::steady_clock;

/// The four sizes: the demo's layout (passages 75/4 m apart across, 128/3 m along)
/// grown in both directions, so the lane count grows with the area.
GarageSpec size_spec(int size) {
  GarageSpec s;
  switch (size) {
    case 0:  // ~10^2 lanes
      s.width = 40;
      s.length = 50;
      s.long_passages = 2;
      s.cross_passages = 2;
      break;
    case 1:  // ~10^3 lanes
      s.width = 112.5;
      s.length = 192;
      s.long_passages = 6;
      s.cross_passages = 4;
      break;
    case 2:  // ~10^4 lanes
      s.width = 300;
      s.length = 512;
      s.long_passages = 16;
      s.cross_passages = 12;
      break;
    default:  // ~10^5 lanes
      s.width = 825;
      s.length = 1408;
      s.long_passages = 44;
      s.cross_passages = 33;
      // No occupancy image: at 0.05 m it would be 465 M dense cells (generate_garage
      // refuses more than 2e8); the static layer is rasterised from the areas at
      // grid_resolution, 0.05 m, in tiles.
      s.occupancy_resolution = 0;
      break;
  }
  return s;
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

/// Per-query minimum over `passes` (noise on a shared machine), then the median.
template <typename F>
double median_of_minimums(std::size_t n, int passes, F&& run_one) {
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  for (int p = 0; p < passes; ++p) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto t0 = Clock::now();
      run_one(i);
      best[i] = std::min(best[i], 1000.0 * ms_since(t0));
    }
  }
  return median(best);
}

/// The floor: a plain Boost.Graph Dijkstra from the end node of the start's closest
/// lane that stops when the start node of the goal's closest lane is settled (the
/// usual stop-by-exception idiom), buffers reused across queries. No mapping, no
/// cuts, no heuristic, no path building: the graph search alone.
struct Floor {
  const laneplan::detail::LaneGraph& g;
  std::vector<double> dist;
  std::vector<laneplan::detail::GraphVertex> pred;
  struct Found {};
  struct Stop : boost::default_dijkstra_visitor {
    laneplan::detail::GraphVertex target;
    void examine_vertex(laneplan::detail::GraphVertex u, const laneplan::detail::LaneGraph&) const {
      if (u == target) throw Found{};
    }
  };
  explicit Floor(const laneplan::detail::LaneGraph& graph)
      : g(graph), dist(boost::num_vertices(graph)), pred(boost::num_vertices(graph)) {}
  double run(laneplan::detail::GraphVertex s, laneplan::detail::GraphVertex t) {
    Stop vis;
    vis.target = t;
    const auto index = boost::get(boost::vertex_index, g);
    try {
      boost::dijkstra_shortest_paths(
          g, s,
          boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
              .distance_map(boost::make_iterator_property_map(dist.begin(), index))
              .weight_map(boost::get(&laneplan::detail::LaneEdge::weight, g))
              .visitor(vis));
    } catch (const Found&) {
    }
    return dist[t];
  }
};

/// Size 4: a route graph of nx x nx junctions `spacing` metres apart, every
/// street two-way and cut into `pieces` edges (Nav2 style: one straight lane
/// per directed edge, joined by node ids), a corridor passage along every
/// street between its junctions and a square intersection at every junction.
/// About 4 * pieces * nx^2 lanes.
laneplan::MapData route_graph_map(int nx, double spacing, int pieces) {
  laneplan::MapData m;
  m.name = "route_graph";
  m.parameters.connect = laneplan::ConnectMode::kNodes;
  // 0.5 m cells: 10^6 lanes of 4 m in 3 m corridors cover 6 km^2 of a 100 km^2
  // box; at 0.5 m their tiles (32 m) stay within the static layer's memory limit.
  m.parameters.grid_resolution = 0.5;
  const double half = 1.5;  // corridor half-width, metres (the importer's 3 m corridor)
  const double r = 3.0;     // junction half-side (the importer's junction radius)
  auto node = [&](int i, int j, int k, bool along_x) {
    if (k == 0) return "j" + std::to_string(i) + "_" + std::to_string(j);
    if (k == pieces)
      return along_x ? "j" + std::to_string(i + 1) + "_" + std::to_string(j)
                     : "j" + std::to_string(i) + "_" + std::to_string(j + 1);
    return std::string(along_x ? "x" : "y") + std::to_string(i) + "_" + std::to_string(j) + "_" +
           std::to_string(k);
  };
  auto rect = [](double x0, double y0, double x1, double y1) {
    laneplan::PolygonData p;
    p.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return p;
  };
  auto add_area = [&](laneplan::AreaKind kind, laneplan::PolygonData poly) {
    laneplan::AreaData a;
    a.kind = kind;
    a.id = "a" + std::to_string(m.areas.size());
    a.feature_index = static_cast<long>(m.areas.size());
    a.polygons.push_back(std::move(poly));
    m.areas.push_back(std::move(a));
  };
  auto add_lane = [&](Point2 p, Point2 q, const std::string& from, const std::string& to) {
    laneplan::LaneData l;
    l.id = "e" + std::to_string(m.lanes.size());
    l.feature_index = static_cast<long>(m.areas.size() + m.lanes.size());
    l.points = {p, q};
    l.from = from;
    l.to = to;
    m.lanes.push_back(std::move(l));
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nx; ++j) {
      const double x = i * spacing, y = j * spacing;
      add_area(laneplan::AreaKind::kIntersection, rect(x - r, y - r, x + r, y + r));
      for (const bool along_x : {true, false}) {
        if ((along_x ? i : j) + 1 >= nx) continue;
        add_area(laneplan::AreaKind::kPassage,
                 along_x ? rect(x + r, y - half, x + spacing - r, y + half)
                         : rect(x - half, y + r, x + half, y + spacing - r));
        for (int k = 0; k < pieces; ++k) {
          const double t0 = spacing * k / pieces, t1 = spacing * (k + 1) / pieces;
          const Point2 p = along_x ? Point2{x + t0, y} : Point2{x, y + t0};
          const Point2 q = along_x ? Point2{x + t1, y} : Point2{x, y + t1};
          add_lane(p, q, node(i, j, k, along_x), node(i, j, k + 1, along_x));
          add_lane(q, p, node(i, j, k + 1, along_x), node(i, j, k, along_x));
        }
      }
    }
  }
  return m;
}

laneplan::MapData size_map(int size, double& width, double& length) {
  if (size == 4) {
    constexpr int kJunctions = 101, kPieces = 25;
    constexpr double kSpacing = 100;
    width = length = (kJunctions - 1) * kSpacing;
    return route_graph_map(kJunctions, kSpacing, kPieces);
  }
  const GarageSpec spec = size_spec(size);
  width = spec.width;
  length = spec.length;
  return laneplan::generate_garage(spec);
}

struct Row {
  int size = 0;
  double width = 0, length = 0;
  std::size_t lanes = 0, intersections = 0, cells = 0;
  double generate_ms = 0, build_ms = 0, hierarchy_ms = 0, prepare_ms = 0,
         peak_mb = 0;  ///< prepare: Case 2 first pass
  std::size_t shortcuts = 0;
  double hierarchy_mb = 0;
  double case1_us = 0, case1_plain_us = 0, closure_us = 0, case2_us = 0, case2_plain_us = 0,
         floor_us = 0;
  double case1_ok = 0, case2_ok = 0;
  std::size_t queries = 0;
  std::size_t mismatches = 0;   ///< hierarchy cost != plain cost (beyond 1e-9 relative)
  std::size_t other_lanes = 0;  ///< same cost, other lanes: ties
};

const char* kHeader =
    "size,width_m,length_m,lanes,intersections,static_cells,generate_ms,build_ms,hierarchy_ms,"
    "shortcuts,hierarchy_mb,case2_first_pass_ms,peak_rss_mb,case1_median_us,case1_plain_median_us,"
    "case1_closure_median_us,case2_median_us,case2_plain_median_us,bgl_floor_median_us,case1_ok,"
    "case2_ok,queries,mismatches,tied_other_lanes";

using Query = std::pair<Pose2, Pose2>;

std::vector<Query> queries_of(const Map& map, std::size_t n, std::uint64_t seed,
                              const laneplan::SampleOptions& where) {
  const auto s = laneplan::sample_free_points(map, n, seed, where);
  const auto g = laneplan::sample_free_points(map, n, seed + 1, where);
  std::vector<Query> out;
  for (std::size_t i = 0; i < std::min(s.size(), g.size()); ++i)
    out.push_back({{s[i].x, s[i].y, 0}, {g[i].x, g[i].y, 0}});
  return out;
}

/// Median over the queries of the per-query minimum of 3 passes (1 at size 4,
/// where a plain search is a whole-graph sweep).
double time_queries(const Planner& planner, const std::vector<Query>& q, int passes) {
  return median_of_minimums(q.size(), passes, [&](std::size_t i) {
    const PlanResult r = planner.plan(q[i].first, q[i].second);
    (void)r;
  });
}

/// Counts queries whose hierarchy cost differs from the plain search's, and ties
/// on other lanes. Returns the share of queries that found a path.
double compare(const Planner& h, const Planner& plain, const std::vector<Query>& q, Row& row) {
  std::size_t ok = 0;
  for (const Query& x : q) {
    const PlanResult a = h.plan(x.first, x.second), b = plain.plan(x.first, x.second);
    ok += a.ok() ? 1 : 0;
    if (a.ok() != b.ok() || std::abs(a.cost - b.cost) > 1e-9 * std::max(1.0, b.cost))
      ++row.mismatches;
    else if (a.lanes != b.lanes)
      ++row.other_lanes;
  }
  return q.empty() ? 0 : static_cast<double>(ok) / q.size();
}

Row run_size(int size, std::size_t queries) {
  Row row;
  row.size = size;
  auto t0 = Clock::now();
  laneplan::MapData data = size_map(size, row.width, row.length);
  row.generate_ms = ms_since(t0);
  t0 = Clock::now();
  const std::shared_ptr<const Map> map = Map::build(std::move(data));
  row.build_ms = ms_since(t0);
  row.lanes = map->lane_count();
  row.intersections = map->stats().intersections;
  row.cells = static_cast<std::size_t>(map->stats().grid_width) * map->stats().grid_height;
  const auto& network = *laneplan::detail::impl_of(*map).network;
  {  // The hierarchy's share of the build, built again alone.
    t0 = Clock::now();
    const laneplan::detail::ContractionHierarchy again(network.graph());
    row.hierarchy_ms = ms_since(t0);
  }
  row.shortcuts = network.hierarchy().shortcut_count();
  row.hierarchy_mb = static_cast<double>(network.hierarchy().bytes()) / 1e6;
  const int passes = size == 4 ? 1 : 3;

  laneplan::PlannerOptions po;
  po.mode = laneplan::SearchMode::kMultiSource;
  const Planner planner(map), plain(map, po);
  // Case 1: passages and parking areas.
  const std::vector<Query> q1 = queries_of(*map, queries, 20240601, {});
  row.case1_ok = compare(planner, plain, q1, row);
  row.case1_us = time_queries(planner, q1, passes);
  row.case1_plain_us = time_queries(plain, q1, passes);
  // A closure: the query closes one lane (any lane), so the plain search runs.
  std::vector<laneplan::PlanRequest> closing;
  for (std::size_t i = 0; i < q1.size(); ++i) {
    laneplan::PlanRequest req;
    req.start = q1[i].first;
    req.goal = q1[i].second;
    const std::string& name = map->lane((i * 7919) % map->lane_count()).name;
    req.closed_lanes = {name.substr(0, name.rfind(':'))};  // the feature id
    closing.push_back(std::move(req));
  }
  row.closure_us = median_of_minimums(closing.size(), passes, [&](std::size_t i) {
    const PlanResult r = planner.plan(closing[i]);
    (void)r;
  });
  // Case 2: both inside intersections (pairs in one intersection included: rare).
  laneplan::SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  const std::vector<Query> q2 = queries_of(*map, queries, 20240603, inter);
  // The first pass builds the crossing fields of every intersection it touches
  // (built on first use; prepare_grids(map) would build all of them, and the
  // whole-map fallback grid, which these queries do not need).
  t0 = Clock::now();
  row.case2_ok = compare(planner, plain, q2, row);
  row.prepare_ms = ms_since(t0);
  row.case2_us = time_queries(planner, q2, passes);
  row.case2_plain_us = time_queries(plain, q2, passes);
  // The floor on the Case 1 queries' closest lanes.
  Floor floor(network.graph());
  std::vector<std::pair<laneplan::detail::GraphVertex, laneplan::detail::GraphVertex>> pairs;
  for (const Query& q : q1) {
    const auto a = map->closest_lanes({q.first.x, q.first.y}),
               b = map->closest_lanes({q.second.x, q.second.y});
    if (a.empty() || b.empty()) continue;
    pairs.emplace_back(laneplan::detail::end_vertex(a.front().lane),
                       laneplan::detail::start_vertex(b.front().lane));
  }
  row.floor_us = median_of_minimums(pairs.size(), passes, [&](std::size_t i) {
    volatile double d = floor.run(pairs[i].first, pairs[i].second);
    (void)d;
  });
  row.queries = q1.size();
  row.peak_mb = peak_rss_mb();
  return row;
}

std::string to_csv(const Row& r) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << r.size << ',' << r.width << ',' << r.length << ',' << r.lanes << ',' << r.intersections
    << ',' << r.cells << ',' << r.generate_ms << ',' << r.build_ms << ',' << r.hierarchy_ms << ','
    << r.shortcuts << ',' << r.hierarchy_mb << ',' << r.prepare_ms << ',' << r.peak_mb << ','
    << r.case1_us << ',' << r.case1_plain_us << ',' << r.closure_us << ',' << r.case2_us << ','
    << r.case2_plain_us << ',' << r.floor_us << ',' << r.case1_ok << ',' << r.case2_ok << ','
    << r.queries << ',' << r.mismatches << ',' << r.other_lanes;
  return o.str();
}

/// Log-log plot: x = lanes, y = milliseconds, one polyline per series.
int plot(const std::string& csv, const std::string& svg) {
  std::ifstream in(csv);
  if (!in) {
    std::cerr << "bench_scaling: cannot read " << csv << "\n";
    return 2;
  }
  std::string line;
  std::getline(in, line);  // header
  struct P {
    double lanes, build_ms, case1_ms, case1_plain_ms, case2_ms, floor_ms;
  };
  std::vector<P> pts;
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(std::atof(cell.c_str()));
    if (f.size() < 19) continue;
    pts.push_back({f[3], f[7], f[13] / 1000, f[14] / 1000, f[16] / 1000, f[18] / 1000});
  }
  if (pts.empty()) {
    std::cerr << "bench_scaling: no rows in " << csv << "\n";
    return 2;
  }
  const double W = 760, H = 420, L = 70, R = 210, T = 30, B = 50;
  const double x0 = 1, x1 = 7, y0 = -3, y1 = 5;  // log10 lanes, log10 ms
  auto X = [&](double lanes) { return L + (std::log10(lanes) - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double ms) {
    const double v = std::clamp(std::log10(std::max(ms, 1e-9)), y0, y1);
    return H - B - (v - y0) / (y1 - y0) * (H - T - B);
  };
  std::ofstream out(svg);
  if (!out) {
    std::cerr << "bench_scaling: cannot write " << svg << "\n";
    return 2;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "width=\""
      << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << L
      << "\" y=\"18\">laneplan scaling: generated garages, a route graph at 1e6 (log-log)</text>\n";
  for (int e = static_cast<int>(x0); e <= static_cast<int>(x1); ++e) {
    const double x = X(std::pow(10.0, e));
    out << "<line x1=\"" << x << "\" y1=\"" << T << "\" x2=\"" << x << "\" y2=\"" << H - B
        << "\" stroke=\"#ddd\"/><text x=\"" << x - 12 << "\" y=\"" << H - B + 18 << "\">1e" << e
        << "</text>\n";
  }
  for (int e = static_cast<int>(y0); e <= static_cast<int>(y1); ++e) {
    const double y = Y(std::pow(10.0, e));
    out << "<line x1=\"" << L << "\" y1=\"" << y << "\" x2=\"" << W - R << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << 20 << "\" y=\"" << y + 4 << "\">1e" << e
        << " ms</text>\n";
  }
  out << "<text x=\"" << (L + W - R) / 2 - 20 << "\" y=\"" << H - 12 << "\">lanes</text>\n";
  const struct {
    const char* name;
    const char* colour;
    double P::*field;
  } series[] = {{"Map::build", "#1f77b4", &P::build_ms},
                {"Case 1 query (median)", "#d62728", &P::case1_ms},
                {"Case 1, no hierarchy", "#ff7f0e", &P::case1_plain_ms},
                {"Case 2 query (median)", "#9467bd", &P::case2_ms},
                {"BGL Dijkstra floor", "#2ca02c", &P::floor_ms}};
  int k = 0;
  for (const auto& s : series) {
    out << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"2\" points=\"";
    for (const P& p : pts) out << X(p.lanes) << ',' << Y(p.*(s.field)) << ' ';
    out << "\"/>\n";
    for (const P& p : pts)
      out << "<circle cx=\"" << X(p.lanes) << "\" cy=\"" << Y(p.*(s.field)) << "\" r=\"3\" fill=\""
          << s.colour << "\"/>\n";
    const double ly = T + 20 + 18 * k++;
    out << "<line x1=\"" << W - R + 10 << "\" y1=\"" << ly << "\" x2=\"" << W - R + 30 << "\" y2=\""
        << ly << "\" stroke=\"" << s.colour << "\" stroke-width=\"2\"/><text x=\"" << W - R + 34
        << "\" y=\"" << ly + 4 << "\">" << s.name << "</text>\n";
  }
  out << "</svg>\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  auto value = [&](const std::string& key) -> const std::string* {
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == key) return &args[i + 1];
    return nullptr;
  };
  if (args.size() == 1 && args[0] == "--header") {
    std::cout << kHeader << "\n";
    return 0;
  }
  if (const std::string* csv = value("--plot")) {
    const std::string* svg = value("--svg");
    if (!svg) {
      std::cerr << "bench_scaling: --plot needs --svg OUT.svg\n";
      return 2;
    }
    return plot(*csv, *svg);
  }
  const std::string* size = value("--size");
  if (!size || size->size() != 1 || (*size)[0] < '0' || (*size)[0] > '4') {
    std::cerr << "usage: bench_scaling --size 0|1|2|3|4 [--queries N] | --header | --plot CSV "
                 "--svg OUT.svg\n";
    return 2;
  }
  std::size_t queries = 200;
  if (const std::string* q = value("--queries")) {
    const long v = std::atol(q->c_str());
    if (v < 1 || v > 100000) {
      std::cerr << "bench_scaling: --queries must be in [1, 100000]\n";
      return 2;
    }
    queries = static_cast<std::size_t>(v);
  }
  std::cout << to_csv(run_size((*size)[0] - '0', queries)) << "\n";
  return 0;
}
