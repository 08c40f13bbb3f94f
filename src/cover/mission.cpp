// plan_mission: sweeps of the areas asked for, visited in the order of least
// transit cost (exact by dynamic programming up to MissionOptions::exact_limit
// areas, insertion moves beyond), each transit a Planner::plan.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "core/geometry.hpp"
#include "cover/area_sweep.hpp"
#include "cover/result_frame.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/error.hpp"
#include "map/map_impl.hpp"
#include "plan/assembly.hpp"

namespace laneplan {

const char* to_string(PartKind kind) { return kind == PartKind::kSweep ? "sweep" : "transit"; }

namespace {

using detail::kInf;

std::string area_name(const AreaData& a) {
  return a.id.empty() ? "#" + std::to_string(a.feature_index) : a.id;
}

[[noreturn]] void bad_area(const std::string& id, const std::string& where, const char* what) {
  std::string message = "area \"";
  message += id;
  message += "\" in ";
  message += where;
  message += what;
  throw UsageError(message);
}

/// The area index of every id, in the order given.
std::vector<std::size_t> resolve_areas(const Map& map, const std::vector<std::string>& ids) {
  if (ids.empty()) throw UsageError("cover --areas: no area id given");
  const std::vector<AreaData>& areas = map.data().areas;
  std::vector<std::size_t> out;
  for (const std::string& id : ids) {
    std::size_t found = areas.size();
    for (std::size_t i = 0; i < areas.size() && found == areas.size(); ++i)
      if (area_name(areas[i]) == id) found = i;
    const std::string where =
        map.data().semantic_file.empty() ? "the map" : map.data().semantic_file;
    if (found == areas.size()) bad_area(id, where, ": no area has this id");
    if (areas[found].kind == AreaKind::kObstacle) bad_area(id, where, " is an obstacle, not swept");
    if (std::find(out.begin(), out.end(), found) != out.end())
      bad_area(id, where, " is given twice");
    out.push_back(found);
  }
  return out;
}

void check_options(const MissionOptions& o) {
  if (!(o.exact_limit >= 1 && o.exact_limit <= 16))
    throw UsageError("MissionOptions.exact_limit = " + std::to_string(o.exact_limit) +
                     " is out of range [1, 16]");
  if (o.angle && !std::isfinite(*o.angle)) throw UsageError("cover --angle: not a finite angle");
}

// --- the visiting order ---------------------------------------------------------------------

/// A sweep visited forwards (0) or backwards (1): state 2 i + o.
struct Stops {
  std::size_t n = 0;
  std::vector<Point2> entry, exit;  ///< per state
};

Stops stops_of(const std::vector<detail::AreaSweep>& sweeps) {
  Stops s;
  s.n = sweeps.size();
  for (const detail::AreaSweep& w : sweeps) {
    s.entry.push_back(w.path.front());
    s.exit.push_back(w.path.back());
    s.entry.push_back(w.path.back());
    s.exit.push_back(w.path.front());
  }
  return s;
}

double plan_cost(const Planner& planner, Point2 a, Point2 b) {
  if (a == b) return 0;
  const PlanResult r = planner.plan(Pose2{a.x, a.y, 0}, Pose2{b.x, b.y, 0});
  return r.ok() ? r.cost : kInf;
}

/// Transit costs: between[s][t] from state s's exit to state t's entry (areas
/// apart), from_start[t], to_start[s] (0 without a start).
struct Costs {
  std::vector<std::vector<double>> between;
  std::vector<double> from_start, to_start;
};

Costs transit_costs(const Planner& planner, const Stops& s, const std::optional<Pose2>& start) {
  const std::size_t m = 2 * s.n;
  Costs c;
  c.between.assign(m, std::vector<double>(m, kInf));
  c.from_start.assign(m, 0.0);
  c.to_start.assign(m, 0.0);
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b)
      if (a / 2 != b / 2) c.between[a][b] = plan_cost(planner, s.exit[a], s.entry[b]);
  if (start) {
    const Point2 p{start->x, start->y};
    for (std::size_t a = 0; a < m; ++a) {
      c.from_start[a] = plan_cost(planner, p, s.entry[a]);
      c.to_start[a] = plan_cost(planner, s.exit[a], p);
    }
  }
  return c;
}

double order_cost(const Costs& c, const std::vector<std::size_t>& order) {
  if (order.empty()) return 0;
  double total = c.from_start[order.front()] + c.to_start[order.back()];
  for (std::size_t k = 1; k < order.size(); ++k) total += c.between[order[k - 1]][order[k]];
  return total;
}

/// The least-cost order of states, one per area: Held-Karp over (areas seen,
/// last state).
std::vector<std::size_t> exact_order(const Costs& c, std::size_t n) {
  const std::size_t m = 2 * n, full = std::size_t{1} << n;
  std::vector<double> dp(full * m, kInf);
  std::vector<std::size_t> from(full * m, SIZE_MAX);
  for (std::size_t t = 0; t < m; ++t) dp[(std::size_t{1} << (t / 2)) * m + t] = c.from_start[t];
  for (std::size_t mask = 1; mask < full; ++mask)
    for (std::size_t last = 0; last < m; ++last) {
      const double v = dp[mask * m + last];
      if (v == kInf) continue;
      for (std::size_t t = 0; t < m; ++t) {
        const std::size_t bit = std::size_t{1} << (t / 2);
        if (mask & bit) continue;
        const double w = v + c.between[last][t];
        if (w < dp[(mask | bit) * m + t]) {
          dp[(mask | bit) * m + t] = w;
          from[(mask | bit) * m + t] = last;
        }
      }
    }
  std::size_t best = 0;
  for (std::size_t t = 1; t < m; ++t)
    if (dp[(full - 1) * m + t] + c.to_start[t] < dp[(full - 1) * m + best] + c.to_start[best])
      best = t;
  std::vector<std::size_t> order;
  for (std::size_t mask = full - 1, t = best; t != SIZE_MAX;) {
    order.push_back(t);
    const std::size_t prev = from[mask * m + t];
    mask &= ~(std::size_t{1} << (t / 2));
    t = prev;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

/// Nearest neighbour from the start (or the cheapest first sweep).
std::vector<std::size_t> nearest_order(const Costs& c, std::size_t n) {
  std::vector<std::size_t> order;
  std::vector<char> used(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t best = SIZE_MAX;
    double cost = kInf;
    for (std::size_t t = 0; t < 2 * n; ++t) {
      if (used[t / 2]) continue;
      const double w = order.empty() ? c.from_start[t] : c.between[order.back()][t];
      if (best == SIZE_MAX || w < cost) best = t, cost = w;
    }
    used[best / 2] = 1;
    order.push_back(best);
  }
  return order;
}

/// The order with order[i .. j] driven backwards: the same sweeps in reverse,
/// each in the other direction (state ^ 1).
std::vector<std::size_t> reversed_run(std::vector<std::size_t> order, std::size_t i,
                                      std::size_t j) {
  std::reverse(order.begin() + static_cast<long>(i), order.begin() + static_cast<long>(j) + 1);
  for (std::size_t k = i; k <= j; ++k) order[k] ^= 1U;
  return order;
}

/// One improving move, if any: a run of 1-3 sweeps moved elsewhere (as it is
/// or backwards), or a run reversed in place (2-opt).
bool improve_once(const Costs& c, std::vector<std::size_t>& order) {
  const std::size_t n = order.size();
  const double now = order_cost(c, order);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      std::vector<std::size_t> trial = reversed_run(order, i, j);
      if (order_cost(c, trial) < now - 1e-9) return order = std::move(trial), true;
    }
  for (std::size_t len = 1; len <= 3 && len < n; ++len)
    for (std::size_t i = 0; i + len <= n; ++i) {
      std::vector<std::size_t> run(order.begin() + static_cast<long>(i),
                                   order.begin() + static_cast<long>(i + len));
      std::vector<std::size_t> rest = order;
      rest.erase(rest.begin() + static_cast<long>(i), rest.begin() + static_cast<long>(i + len));
      for (int back = 0; back < 2; ++back) {
        if (back) run = reversed_run(run, 0, run.size() - 1);
        for (std::size_t pos = 0; pos <= rest.size(); ++pos) {
          std::vector<std::size_t> trial = rest;
          trial.insert(trial.begin() + static_cast<long>(pos), run.begin(), run.end());
          if (order_cost(c, trial) < now - 1e-9) return order = std::move(trial), true;
        }
      }
    }
  return false;
}

/// Beyond the exact limit: nearest neighbour, then local search (run moves and
/// reversals) restarted from kKicks random double-bridge changes of the best
/// order (a fixed seed: the same answer every run).
std::vector<std::size_t> heuristic_order(const Costs& c, std::size_t n) {
  constexpr int kKicks = 40;
  std::vector<std::size_t> best = nearest_order(c, n);
  while (improve_once(c, best)) {
  }
  std::mt19937 rng(1);
  for (int kick = 0; kick < kKicks && n >= 8; ++kick) {
    std::array<std::size_t, 3> cut{};
    for (std::size_t& x : cut) x = 1 + rng() % (n - 1);
    std::sort(cut.begin(), cut.end());
    if (cut[0] == cut[1] || cut[1] == cut[2]) continue;
    std::vector<std::size_t> trial(best.begin(), best.begin() + static_cast<long>(cut[0]));
    trial.insert(trial.end(), best.begin() + static_cast<long>(cut[2]), best.end());
    trial.insert(trial.end(), best.begin() + static_cast<long>(cut[1]),
                 best.begin() + static_cast<long>(cut[2]));
    trial.insert(trial.end(), best.begin() + static_cast<long>(cut[0]),
                 best.begin() + static_cast<long>(cut[1]));
    while (improve_once(c, trial)) {
    }
    if (order_cost(c, trial) < order_cost(c, best) - 1e-9) best = std::move(trial);
  }
  return best;
}

// --- the mission's path ---------------------------------------------------------------------

void append_points(Path& path, const Path& more) {
  const bool joint = !path.empty() && !more.empty() && path.back().x == more.front().x &&
                     path.back().y == more.front().y;
  path.insert(path.end(), more.begin() + (joint && !more.empty() ? 1 : 0), more.end());
}

Path sweep_points(std::vector<Point2> poly, bool reversed, double spacing) {
  if (reversed) std::reverse(poly.begin(), poly.end());
  std::vector<detail::Piece> pieces;
  for (std::size_t i = 1; i < poly.size(); ++i) pieces.push_back({poly[i - 1], poly[i], kNoLane});
  if (pieces.empty()) pieces.push_back({poly.front(), poly.front(), kNoLane});
  Path out;
  detail::densify(pieces, spacing, 0.0, out);
  return out;
}

/// A transit's part; kNoPath when the planner finds none.
bool add_transit(const Planner& planner, Point2 a, Point2 b, std::size_t to_area, Mission& m) {
  if (a == b) return true;
  PlanResult r = planner.plan(Pose2{a.x, a.y, 0}, Pose2{b.x, b.y, 0});
  if (!r.ok()) {
    m.status = r.status == PlanStatus::kOk ? PlanStatus::kNoPath : r.status;
    // In the map frame, as the caller knows the map.
    const Point2 ma = detail::to_map_frame(planner.map(), a),
                 mb = detail::to_map_frame(planner.map(), b);
    m.message = "no transit from (" + std::to_string(ma.x) + ", " + std::to_string(ma.y) +
                ") to (" + std::to_string(mb.x) + ", " + std::to_string(mb.y) + "): " + r.message;
    return false;
  }
  MissionPart part;
  part.kind = PartKind::kTransit;
  part.first_point = m.path.empty() ? 0 : m.path.size() - 1;
  append_points(m.path, r.path);
  part.last_point = m.path.size() - 1;
  part.length = r.length;
  part.area = to_area;
  m.transit_length += r.length;
  m.transit_cost += r.cost;
  part.transit = std::move(r);
  m.parts.push_back(std::move(part));
  return true;
}

AreaCoverage coverage_of(const Map& map, const detail::AreaSweep& w, bool reversed, double width) {
  const detail::CoverageFigures f = detail::measure_coverage(map, w.area, w.path, width);
  AreaCoverage a;
  a.id = area_name(map.data().areas[w.area]);
  a.area = w.area;
  a.angle = w.angle;
  a.reversed = reversed;
  a.cells = w.cells;
  a.swaths = w.swaths;
  if (reversed) {
    std::reverse(a.swaths.begin(), a.swaths.end());
    for (auto& s : a.swaths) std::reverse(s.begin(), s.end());
  }
  a.grid_cells = f.cells;
  a.covered = f.covered;
  a.coverage = f.ratio;
  a.overlap = f.overlap;
  a.length = w.length;
  a.turns = w.turns;
  a.uncovered = f.uncovered;
  return a;
}

void add_figures(const Map& map, double width, Mission& m) {
  std::size_t cells = 0, covered = 0;
  for (const AreaCoverage& a : m.areas) {
    cells += a.grid_cells;
    covered += a.covered;
    m.sweep_length += a.length;
    m.turns += a.turns;
  }
  m.coverage = cells == 0 ? 1.0 : static_cast<double>(covered) / static_cast<double>(cells);
  const double res = map.static_layer().frame().resolution;
  m.overlap =
      covered == 0 ? 0.0 : m.sweep_length * width / (static_cast<double>(covered) * res * res) - 1;
  m.length = detail::path_length(m.path);
}

}  // namespace

Mission plan_mission(const Planner& planner, const MissionOptions& options) {
  check_options(options);
  if (auto far = detail::in_local_frame(planner, options, &plan_mission)) return *far;
  const Map& map = planner.map();
  const std::vector<std::size_t> areas = resolve_areas(map, options.areas);
  detail::SweepParams params;
  params.width = options.width;
  params.angle = options.angle;
  std::vector<detail::AreaSweep> sweeps;
  sweeps.reserve(areas.size());
  for (std::size_t a : areas) sweeps.push_back(detail::sweep_area(map, a, params));
  Mission m;
  if (options.start) {  // a start the planner refuses is the mission's status
    const Point2 p{options.start->x, options.start->y};
    const PlanResult probe = planner.plan(*options.start, Pose2{p.x, p.y, 0});
    if (!probe.ok()) {
      m.status = probe.status;
      m.message = probe.message;
      return m;
    }
  }
  const Stops stops = stops_of(sweeps);
  const Costs costs = transit_costs(planner, stops, options.start);
  const bool exact = static_cast<int>(areas.size()) <= options.exact_limit;
  const std::vector<std::size_t> order =
      exact ? exact_order(costs, areas.size()) : heuristic_order(costs, areas.size());
  if (!std::isfinite(order_cost(costs, order))) {
    m.message = "some areas cannot be reached from the others (or the start) on the map";
    return m;
  }
  m.order_exact = exact;
  const double spacing = planner.options().spacing;
  if (options.start) {
    if (!add_transit(planner, {options.start->x, options.start->y}, stops.entry[order.front()], 0,
                     m))
      return m;
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t state = order[k], i = state / 2;
    if (k > 0 && !add_transit(planner, stops.exit[order[k - 1]], stops.entry[state], k, m))
      return m;
    MissionPart part;
    part.kind = PartKind::kSweep;
    part.first_point = m.path.empty() ? 0 : m.path.size() - 1;
    append_points(m.path, sweep_points(sweeps[i].path, state % 2 == 1, spacing));
    part.last_point = m.path.size() - 1;
    part.length = sweeps[i].length;
    part.area = k;
    m.parts.push_back(std::move(part));
    m.areas.push_back(coverage_of(map, sweeps[i], state % 2 == 1, options.width));
  }
  if (options.start && !add_transit(planner, stops.exit[order.back()],
                                    {options.start->x, options.start->y}, order.size(), m))
    return m;
  add_figures(map, options.width, m);
  m.status = PlanStatus::kOk;
  return m;
}

}  // namespace laneplan
