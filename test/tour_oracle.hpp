// An oracle for lane tours, written from the Map's public lanes and successors
// alone (not the library's lane graph, flow or patching): shortest drives between
// lanes, the assignment bound by dynamic programming over subsets, the exact
// optimum by Held-Karp, and checks of a tour's route. For small required sets.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "laneplan/coverage.hpp"
#include "laneplan/map.hpp"
#include "laneplan/route.hpp"

namespace laneplan::test {

constexpr double kTourInf = std::numeric_limits<double>::infinity();

/// The required lanes by the definition of TourLanes.
inline std::vector<LaneIndex> tour_required(const Map& map, TourLanes which) {
  std::vector<LaneIndex> out;
  for (const Lane& l : map.lanes()) {
    if (!l.usable()) continue;
    const Point2 mid{0.5 * (l.start.x + l.end.x), 0.5 * (l.start.y + l.end.y)};
    bool inter = false;
    for (const AreaRef& a : map.locate_all(mid)) inter |= a.kind == AreaKind::kIntersection;
    if (which == TourLanes::kAll || !inter) out.push_back(l.index);
  }
  return out;
}

/// Least cost from leaving lane `from` (at its end) to entering lane `to` (at its
/// start): connection gaps in metres, lanes in between at their cost.
inline std::vector<double> drive_costs(const Map& map, LaneIndex from) {
  // dist[x]: least cost to arrive at the start of lane x.
  std::vector<double> dist(map.lane_count(), kTourInf);
  using Item = std::pair<double, LaneIndex>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  auto relax = [&](LaneIndex u, double base) {
    const Lane& lu = map.lane(u);
    for (LaneIndex v : map.successors(u)) {
      const Lane& lv = map.lane(v);
      const double d = base + std::hypot(lv.start.x - lu.end.x, lv.start.y - lu.end.y);
      if (d < dist[v]) {
        dist[v] = d;
        heap.push({d, v});
      }
    }
  };
  relax(from, 0.0);
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v] || !map.lane(v).usable()) continue;
    relax(v, d + map.lane(v).cost);
  }
  return dist;
}

/// d[i][j]: drive cost from required lane i's end to required lane j's start.
inline std::vector<std::vector<double>> drive_matrix(const Map& map,
                                                     const std::vector<LaneIndex>& req) {
  std::vector<std::vector<double>> d(req.size(), std::vector<double>(req.size()));
  for (std::size_t i = 0; i < req.size(); ++i) {
    const std::vector<double> all = drive_costs(map, req[i]);
    for (std::size_t j = 0; j < req.size(); ++j) d[i][j] = all[req[j]];
  }
  return d;
}

/// Least-cost assignment of every row to a distinct column, by DP over subsets.
inline double assignment_dp(const std::vector<std::vector<double>>& d) {
  const std::size_t n = d.size();
  std::vector<double> best(std::size_t{1} << n, kTourInf);
  best[0] = 0;
  for (std::size_t mask = 0; mask < best.size(); ++mask) {
    if (best[mask] == kTourInf) continue;
    const auto row = static_cast<std::size_t>(__builtin_popcountll(mask));
    if (row >= n) continue;
    for (std::size_t j = 0; j < n; ++j)
      if (!(mask >> j & 1U))
        best[mask | std::size_t{1} << j] =
            std::min(best[mask | std::size_t{1} << j], best[mask] + d[row][j]);
  }
  return best.back();
}

/// Least cost of a cyclic order of all rows (asymmetric TSP), Held-Karp.
inline double atsp_held_karp(const std::vector<std::vector<double>>& d) {
  const std::size_t n = d.size();
  if (n == 0) return 0;
  if (n == 1) return d[0][0];
  const std::size_t full = std::size_t{1} << (n - 1);  // subsets of 1..n-1
  std::vector<double> dp(full * n, kTourInf);
  for (std::size_t j = 1; j < n; ++j) dp[(std::size_t{1} << (j - 1)) * n + j] = d[0][j];
  for (std::size_t mask = 1; mask < full; ++mask)
    for (std::size_t last = 1; last < n; ++last) {
      const double v = dp[mask * n + last];
      if (v == kTourInf) continue;
      for (std::size_t j = 1; j < n; ++j) {
        const std::size_t bit = std::size_t{1} << (j - 1);
        if (mask & bit) continue;
        double& t = dp[(mask | bit) * n + j];
        t = std::min(t, v + d[last][j]);
      }
    }
  double best = kTourInf;
  for (std::size_t last = 1; last < n; ++last)
    best = std::min(best, dp[(full - 1) * n + last] + d[last][0]);
  return best;
}

inline bool on_segment(const Lane& l, const PathPoint& p) {
  const double dx = l.end.x - l.start.x, dy = l.end.y - l.start.y;
  const double t = std::clamp(
      ((p.x - l.start.x) * dx + (p.y - l.start.y) * dy) / std::max(1e-300, dx * dx + dy * dy), 0.0,
      1.0);
  return std::hypot(p.x - l.start.x - t * dx, p.y - l.start.y - t * dy) < 1e-7;
}

/// "" when the tour's route drives every lane of `req` but `unreachable`; the
/// lanes of the tour proper (between the legs of a start) each follow the one
/// before (and, without a start, the first follows the last); every path step
/// along a lane runs in its direction; the path ends where it starts.
inline std::string check_tour_route(const Map& map, const LaneTour& tour,
                                    const std::vector<LaneIndex>& req) {
  if (!tour.ok()) return std::string("status ") + to_string(tour.status) + ": " + tour.message;
  std::vector<char> driven(map.lane_count(), 0);
  for (LaneIndex i : tour.lanes) driven[i] = 1;
  for (LaneIndex r : req)
    if (!driven[r] &&
        std::find(tour.unreachable.begin(), tour.unreachable.end(), r) == tour.unreachable.end())
      return "required lane " + map.lane(r).name + " is not driven";
  const std::size_t first = tour.leg_out ? tour.leg_out->lanes.size() : 0;
  const std::size_t last = tour.lanes.size() - (tour.leg_back ? tour.leg_back->lanes.size() : 0);
  if (last <= first) return "the tour drives no lane";
  const bool closed = !tour.leg_out;
  for (std::size_t k = first; k < last; ++k) {
    if (!map.lane(tour.lanes[k]).usable()) return "unusable lane driven";
    if (k + 1 == last && !closed) break;
    const LaneIndex a = tour.lanes[k], b = tour.lanes[k + 1 == last ? first : k + 1];
    const auto& s = map.successors(a);
    if (std::find(s.begin(), s.end(), b) == s.end())
      return "lane " + map.lane(b).name + " does not follow " + map.lane(a).name;
  }
  for (std::size_t i = 1; i < tour.path.size(); ++i) {
    const PathPoint &a = tour.path[i - 1], &b = tour.path[i];
    if (a.lane == kNoLane || a.lane != b.lane || std::hypot(b.x - a.x, b.y - a.y) < 1e-9) continue;
    const Lane& l = map.lane(a.lane);
    if (!on_segment(l, a) || !on_segment(l, b)) continue;  // a connection gap into it
    const double h = std::atan2(b.y - a.y, b.x - a.x);
    const double diff = std::abs(std::remainder(h - l.heading, 2 * M_PI));
    if (diff > 1e-6) return "a path step runs against lane " + l.name;
  }
  if (tour.path.empty()) return "no path";
  const PathPoint &f = tour.path.front(), &l = tour.path.back();
  if (std::hypot(f.x - l.x, f.y - l.y) > 1e-9) return "the path does not end where it starts";
  // The route as written (every lane and gap, with lengths) adds up to the length.
  double sum = 0;
  for (const RouteStep& s : driven_route(map, tour)) sum += s.length;
  if (std::abs(sum - tour.length) > 1e-6 * std::max(1.0, tour.length))
    return "the route's steps add up to " + std::to_string(sum) + " m, the length is " +
           std::to_string(tour.length);
  return "";
}

}  // namespace laneplan::test
