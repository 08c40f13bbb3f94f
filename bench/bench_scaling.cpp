// Scaling benchmark: generated garages of about 10^2, 10^3,
// 10^4 and 10^5 lanes; per size the build time, the peak memory, the Case 1 and
// Case 2 query medians and, as the floor, a plain Boost.Graph Dijkstra on the same
// lane graph between the same lanes.
//
//   bench_scaling --size S [--queries N]     one size (0..3) in this process: prints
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
#include "map/map_impl.hpp"

namespace {

using laneplan::GarageSpec;
using laneplan::Map;
using laneplan::Planner;
using laneplan::PlanResult;
using laneplan::Point2;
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
      // At 0.05 m the static layer would have 465 M cells, over the 2^28-cell
      // guard of StaticLayer::build (256 MB a layer): 0.1 m cells (116 M) here.
      s.occupancy_resolution = 0.1;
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

struct Row {
  int size = 0;
  double width = 0, length = 0;
  std::size_t lanes = 0, intersections = 0, cells = 0;
  double generate_ms = 0, build_ms = 0, prepare_ms = 0,
         peak_mb = 0;  ///< prepare: Case 2 first pass
  double case1_us = 0, case2_us = 0, floor_us = 0;
  double case1_ok = 0, case2_ok = 0;
  std::size_t queries = 0;
};

const char* kHeader =
    "size,width_m,length_m,lanes,intersections,static_cells,generate_ms,build_ms,case2_first_pass_"
    "ms,"
    "peak_rss_mb,case1_median_us,case2_median_us,bgl_floor_median_us,case1_ok,case2_ok,queries";

Row run_size(int size, std::size_t queries) {
  Row row;
  row.size = size;
  const GarageSpec spec = size_spec(size);
  row.width = spec.width;
  row.length = spec.length;
  auto t0 = Clock::now();
  laneplan::MapData data = laneplan::generate_garage(spec);
  row.generate_ms = ms_since(t0);
  t0 = Clock::now();
  const std::shared_ptr<const Map> map = Map::build(std::move(data));
  row.build_ms = ms_since(t0);
  row.lanes = map->lane_count();
  row.intersections = map->stats().intersections;
  row.cells = static_cast<std::size_t>(map->stats().grid_width) * map->stats().grid_height;

  const Planner planner(map);
  // Case 1: passages and parking areas.
  const auto s1 = laneplan::sample_free_points(*map, queries, 20240601);
  const auto g1 = laneplan::sample_free_points(*map, queries, 20240602);
  const std::size_t n1 = std::min(s1.size(), g1.size());
  std::size_t ok1 = 0;
  for (std::size_t i = 0; i < n1; ++i)
    ok1 += planner.plan({s1[i].x, s1[i].y, 0}, {g1[i].x, g1[i].y, 0}).ok() ? 1 : 0;
  row.case1_us = median_of_minimums(n1, 3, [&](std::size_t i) {
    const PlanResult r = planner.plan({s1[i].x, s1[i].y, 0}, {g1[i].x, g1[i].y, 0});
    (void)r;
  });
  row.case1_ok = n1 ? static_cast<double>(ok1) / n1 : 0;
  // Case 2: both inside intersections (pairs in one intersection included: rare).
  laneplan::SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  const auto s2 = laneplan::sample_free_points(*map, queries, 20240603, inter);
  const auto g2 = laneplan::sample_free_points(*map, queries, 20240604, inter);
  const std::size_t n2 = std::min(s2.size(), g2.size());
  // The first pass builds the crossing fields of every intersection it touches
  // (built on first use; Map::prepare_grids() would build all of them, and the
  // whole-map fallback grid, which a 10^5-lane garage does not need here).
  std::size_t ok2 = 0;
  t0 = Clock::now();
  for (std::size_t i = 0; i < n2; ++i)
    ok2 += planner.plan({s2[i].x, s2[i].y, 0}, {g2[i].x, g2[i].y, 0}).ok() ? 1 : 0;
  row.prepare_ms = ms_since(t0);
  row.case2_us = median_of_minimums(n2, 3, [&](std::size_t i) {
    const PlanResult r = planner.plan({s2[i].x, s2[i].y, 0}, {g2[i].x, g2[i].y, 0});
    (void)r;
  });
  row.case2_ok = n2 ? static_cast<double>(ok2) / n2 : 0;
  // The floor on the Case 1 queries' closest lanes.
  Floor floor(laneplan::detail::impl_of(*map).network->graph());
  std::vector<std::pair<laneplan::detail::GraphVertex, laneplan::detail::GraphVertex>> pairs;
  for (std::size_t i = 0; i < n1; ++i) {
    const auto a = map->closest_lanes(s1[i]), b = map->closest_lanes(g1[i]);
    if (a.empty() || b.empty()) continue;
    pairs.push_back({laneplan::detail::end_vertex(a.front().lane),
                     laneplan::detail::start_vertex(b.front().lane)});
  }
  row.floor_us = median_of_minimums(pairs.size(), 3, [&](std::size_t i) {
    volatile double d = floor.run(pairs[i].first, pairs[i].second);
    (void)d;
  });
  row.queries = n1;
  row.peak_mb = peak_rss_mb();
  return row;
}

std::string to_csv(const Row& r) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << r.size << ',' << r.width << ',' << r.length << ',' << r.lanes << ',' << r.intersections
    << ',' << r.cells << ',' << r.generate_ms << ',' << r.build_ms << ',' << r.prepare_ms << ','
    << r.peak_mb << ',' << r.case1_us << ',' << r.case2_us << ',' << r.floor_us << ',' << r.case1_ok
    << ',' << r.case2_ok << ',' << r.queries;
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
    double lanes, build_ms, case1_ms, case2_ms, floor_ms;
  };
  std::vector<P> pts;
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(std::atof(cell.c_str()));
    if (f.size() < 13) continue;
    pts.push_back({f[3], f[7], f[10] / 1000, f[11] / 1000, f[12] / 1000});
  }
  if (pts.empty()) {
    std::cerr << "bench_scaling: no rows in " << csv << "\n";
    return 2;
  }
  const double W = 760, H = 420, L = 70, R = 210, T = 30, B = 50;
  const double x0 = 1, x1 = 6, y0 = -3, y1 = 5;  // log10 lanes, log10 ms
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
      << "\" y=\"18\">laneplan scaling on generated garages (log-log)</text>\n";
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
  if (!size || size->size() != 1 || (*size)[0] < '0' || (*size)[0] > '3') {
    std::cerr << "usage: bench_scaling --size 0|1|2|3 [--queries N] | --header | --plot CSV "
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
