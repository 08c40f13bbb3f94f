// Case 1 mapping (Sec. III-B 1 and 2): Psi, the three rules per lane, the
// obstacle check of every cut and the widening when no cut is free.
#include "plan/candidates.hpp"

#include <algorithm>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"
#include "plan/dubins.hpp"

namespace laneplan::detail {

namespace {

Point2 at(const Lane& l, double t) {
  if (t <= 0) return l.start;
  if (t >= 1) return l.end;
  return lerp(l.start, l.end, t);
}

/// A member of Psi: a closest lane, or a reverse lane of one.
struct PsiLane {
  LaneIndex lane;
  bool reverse_only;  ///< only a reverse lane of the closest ones
};

/// Sorts Psi by lane and keeps one entry per lane; a lane that is both closest
/// and reverse counts as closest.
void unique_psi(std::vector<PsiLane>& psi) {
  std::sort(psi.begin(), psi.end(), [](const PsiLane& a, const PsiLane& b) {
    return a.lane != b.lane ? a.lane < b.lane : a.reverse_only < b.reverse_only;
  });
  psi.erase(std::unique(psi.begin(), psi.end(),
                        [](const PsiLane& a, const PsiLane& b) { return a.lane == b.lane; }),
            psi.end());
}

/// Psi: the given lanes (the closest ones, all tied) and their reverse lanes.
std::vector<PsiLane> psi_of(const Map& map, const std::vector<LaneDistance>& near) {
  std::vector<PsiLane> psi;
  for (const LaneDistance& d : near) {
    psi.push_back({d.lane, false});
    for (LaneIndex r : map.reverse_lanes(d.lane)) psi.push_back({r, true});
  }
  unique_psi(psi);
  return psi;
}

/// The mapping rules of Sec. III-B 1) and 2) for lane k of Psi, with the goal's
/// "before the start" rule taken as the predecessors' end nodes (docs/design.md).
/// Under ReverseMapping::kProjectionOnly a reverse lane gives a candidate only
/// where p projects onto it. Every cut is obstacle-checked; its length is part of
/// the cost, so a long cut is taken only when it shortens the whole path. The part
/// of the lane travelled costs its share of Lane::cost.
void add_candidates(const QueryLimits& q, const PlannerOptions& o, Point2 p, const PsiLane& k_in,
                    End end, std::optional<double> heading, std::vector<Candidate>& out) {
  const Map& map = q.map();
  const LaneIndex k = k_in.lane;
  const Lane& lane = map.lane(k);
  // The foot snapped onto an end within the tolerance (docs/design.md §3.15): a
  // point level with a lane end takes the end's rule however the map is turned.
  const Projection foot = project(p, lane.start, lane.end);
  const double t = foot.t;
  if (k_in.reverse_only && o.reverse_mapping == ReverseMapping::kProjectionOnly && !foot.inside())
    return;
  auto add = [&](LaneIndex i, double ti) {
    if (!q.usable(i)) return;
    const Lane& l = map.lane(i);
    Candidate c;
    c.lane = i;
    c.t = ti;
    c.match = at(l, ti);
    c.cut = distance(p, c.match);
    const bool clear = end == End::kStart ? q.segment_free(p, c.match) : q.segment_free(c.match, p);
    if (!clear) return;
    if (heading) {
      c.turn_cost = heading_cost(o, p, *heading, c, l.heading, end);
      c.cut += c.turn_cost;
    }
    c.cost = end == End::kStart ? c.cut + (1 - ti) * l.cost : ti * l.cost + c.cut;
    out.push_back(c);
  };
  if (foot.interior()) {
    add(k, t);
  } else if (end == End::kStart) {
    if (t <= 0) {
      add(k, 0);
    } else {
      for (LaneIndex u : map.successors(k)) add(u, 0);
    }
  } else {
    if (t >= 1) {
      add(k, 1);
    } else {
      for (LaneIndex v : map.predecessors(k)) add(v, 1);
    }
  }
}

/// Sorted by (lane, t), the cheapest of each.
void sort_unique(std::vector<Candidate>& out) {
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.lane != b.lane ? a.lane < b.lane : (a.t != b.t ? a.t < b.t : a.cost < b.cost);
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Candidate& a, const Candidate& b) {
                          return a.lane == b.lane && a.t == b.t;
                        }),
            out.end());
}

}  // namespace

double heading_cost(const PlannerOptions& o, Point2 p, double heading, const Candidate& c,
                    double lane_heading, End end) {
  const double straight = distance(p, c.match);
  if (o.min_turn_radius > 0) {
    const Pose2 at{p.x, p.y, heading}, on{c.match.x, c.match.y, lane_heading};
    const std::optional<DubinsPath> d = end == End::kStart
                                            ? shortest_dubins(at, on, o.min_turn_radius)
                                            : shortest_dubins(on, at, o.min_turn_radius);
    return d ? std::max(0.0, d->length - straight) : 0.0;
  }
  const Point2 d = end == End::kStart ? c.match - p : p - c.match;
  const double dir = straight > 1e-9 ? std::atan2(d.y, d.x) : lane_heading;
  return o.turn_weight * angle_between(heading, dir);
}

std::vector<Candidate> on_lane_candidates(const QueryLimits& q, const PlannerOptions& o, Point2 p,
                                          End end, std::optional<double> heading) {
  std::vector<Candidate> out;
  for (const LaneDistance& d : q.map().lanes_within(p, o.on_lane_tolerance))
    add_candidates(q, o, p, PsiLane{d.lane, false}, end, heading, out);
  sort_unique(out);
  return out;
}

std::vector<Candidate> map_point(const QueryLimits& q, const PlannerOptions& o, Point2 p, End end,
                                 std::optional<double> heading) {
  const Map& map = q.map();
  std::vector<Candidate> out;
  for (const PsiLane& k : psi_of(map, map.closest_lanes(p, o.tie_tolerance)))
    add_candidates(q, o, p, k, end, heading, out);
  if (out.empty()) {
    // Every cut from Psi crosses an obstacle: widen to the nearest lanes.
    for (const PsiLane& k :
         psi_of(map, map.nearest_lanes(p, static_cast<std::size_t>(o.widen_lanes))))
      add_candidates(q, o, p, k, end, heading, out);
  }
  // Beyond the paper: every lane within cut_radius, on top of what the rules gave,
  // so a radius never removes a candidate (nor the widening).
  if (o.cut_radius > 0) {
    for (const LaneDistance& d : map.lanes_within(p, o.cut_radius))
      add_candidates(q, o, p, PsiLane{d.lane, false}, end, heading, out);
  }
  sort_unique(out);
  return out;
}

}  // namespace laneplan::detail
