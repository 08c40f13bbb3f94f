#include "map/road_network.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"
#include "laneplan/error.hpp"
#include "map/contraction_hierarchy.hpp"
#include "map/lane_graph.hpp"

namespace laneplan::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// CGAL 5.5's AABB tree is 3-D: lanes live in the plane z = 0.
using Segment3 = K::Segment_3;
using SegmentIterator = std::vector<Segment3>::const_iterator;
using Primitive = CGAL::AABB_segment_primitive<K, SegmentIterator>;
using Traits = CGAL::AABB_traits<K, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;

constexpr double kMinVertexGap = 1e-3;  // consecutive vertices closer than 1 mm merge
constexpr const char* kNoFromNode =
    "lane has no from node (properties.from), which connect: nodes needs";
constexpr const char* kNoToNode = "lane has no to node (properties.to), which connect: nodes needs";

bool contains(const std::vector<LaneIndex>& v, LaneIndex x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

class LaneTree {
 public:
  explicit LaneTree(const std::vector<Lane>& lanes) {
    segments_.reserve(lanes.size());
    for (const Lane& l : lanes)
      segments_.emplace_back(K::Point_3(l.start.x, l.start.y, 0), K::Point_3(l.end.x, l.end.y, 0));
    if (!segments_.empty()) {
      tree_.insert(segments_.cbegin(), segments_.cend());
      tree_.build();
      // Built eagerly so that const queries never mutate the tree (thread safety).
      tree_.accelerate_distance_queries();
    }
  }
  bool empty() const { return segments_.empty(); }
  LaneIndex closest(Point2 p) const {
    const auto pp = tree_.closest_point_and_primitive(K::Point_3(p.x, p.y, 0));
    return static_cast<LaneIndex>(pp.second - segments_.cbegin());
  }
  void in_box(Point2 p, double r, std::vector<LaneIndex>& out) const {
    const CGAL::Bbox_3 box(p.x - r, p.y - r, -1, p.x + r, p.y + r, 1);
    std::vector<Primitive::Id> ids;
    tree_.all_intersected_primitives(box, std::back_inserter(ids));
    for (const auto& id : ids) out.push_back(static_cast<LaneIndex>(id - segments_.cbegin()));
  }

 private:
  std::vector<Segment3> segments_;
  Tree tree_;
};

RoadNetwork::RoadNetwork(const MapData& data, const MapOptions& options,
                         const SegmentFree& segment_free) {
  make_lanes(data, options, segment_free);
  tree_ = std::make_unique<LaneTree>(lanes_);
  connect(data, options);
  find_reverse(options);
  make_graph(segment_free);
  hierarchy_ = std::make_unique<ContractionHierarchy>(*graph_);
}

RoadNetwork::~RoadNetwork() = default;

void RoadNetwork::make_lanes(const MapData& data, const MapOptions& options,
                             const SegmentFree& segment_free) {
  for (std::size_t f = 0; f < data.lanes.size(); ++f) {
    const LaneData& ld = data.lanes[f];
    const auto fail = [&](const std::string& message) {
      throw MapError(data.semantic_file, ld.feature_index, ld.id, message);
    };
    std::vector<Point2> pts;
    for (const Point2& p : ld.points)
      if (pts.empty() || detail::distance(pts.back(), p) >= kMinVertexGap) pts.push_back(p);
    if (pts.size() < 2) fail("lane has fewer than 2 distinct vertices");
    if (ld.cost && !(std::isfinite(*ld.cost) && *ld.cost > 0.0))
      fail("lane cost must be a finite number > 0");
    if (options.connect == ConnectMode::kNodes) {
      if (ld.from.empty()) fail(kNoFromNode);
      if (ld.to.empty()) fail(kNoToNode);
    }
    double total = 0.0;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) total += detail::distance(pts[k], pts[k + 1]);
    // Cost per metre of this feature: its cost spread over its pieces by length.
    const double rate = ld.cost ? *ld.cost / total : 1.0;
    const std::string base = ld.id.empty() ? "#" + std::to_string(ld.feature_index) : ld.id;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      Lane lane;
      lane.index = static_cast<LaneIndex>(lanes_.size());
      lane.source = f;
      lane.piece = static_cast<int>(k);
      lane.start = pts[k];
      lane.end = pts[k + 1];
      lane.length = detail::distance(lane.start, lane.end);
      lane.cost = ld.cost ? rate * lane.length : lane.length;
      lane.heading = std::atan2(lane.end.y - lane.start.y, lane.end.x - lane.start.x);
      lane.closed = ld.closed;
      lane.blocked = !segment_free(lane.start, lane.end);
      lane.name = base + ":" + std::to_string(k);
      if (lane.usable()) min_cost_per_metre_ = std::min(min_cost_per_metre_, rate);
      lanes_.push_back(std::move(lane));
    }
  }
  successors_.assign(lanes_.size(), {});
  predecessors_.assign(lanes_.size(), {});
  reverse_.assign(lanes_.size(), {});
}

void RoadNetwork::link(LaneIndex i, LaneIndex j) {
  if (i == j || contains(successors_[i], j)) return;
  successors_[i].push_back(j);
  predecessors_[j].push_back(i);
  ++connections_;
}

void RoadNetwork::connect(const MapData& data, const MapOptions& options) {
  // Consecutive pieces of one polyline are always connected.
  for (const Lane& li : lanes_) {
    if (li.index + 1 < static_cast<LaneIndex>(lanes_.size()) &&
        lanes_[li.index + 1].source == li.source)
      link(li.index, li.index + 1);
  }
  if (options.connect != ConnectMode::kNodes) connect_by_geometry(options);
  if (options.connect != ConnectMode::kGeometry) connect_by_nodes(data);
  for (auto& v : successors_) std::sort(v.begin(), v.end());
  for (auto& v : predecessors_) std::sort(v.begin(), v.end());
}

void RoadNetwork::connect_by_geometry(const MapOptions& options) {
  const double dmin = options.connect_distance;
  const double amin = options.connect_angle_deg * kPi / 180.0;
  // Hash lane start points into cells of size dmin: successors are in the 3x3 cells.
  std::unordered_map<long long, std::vector<LaneIndex>> cells;
  auto key = [&](Point2 p, int dc, int dr) {
    const long long c = static_cast<long long>(std::floor(p.x / dmin)) + dc;
    const long long r = static_cast<long long>(std::floor(p.y / dmin)) + dr;
    return c * 73856093LL ^ r * 19349663LL;
  };
  for (const Lane& l : lanes_) cells[key(l.start, 0, 0)].push_back(l.index);
  for (const Lane& li : lanes_) {
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        auto it = cells.find(key(li.end, dc, dr));
        if (it == cells.end()) continue;
        for (LaneIndex j : it->second) {
          const Lane& lj = lanes_[j];
          if (below(detail::distance(lj.start, li.end), dmin) &&
              below(angle_between(lj.heading, li.heading), amin, kAngleTolerance))
            link(li.index, j);
        }
      }
    }
  }
}

void RoadNetwork::connect_by_nodes(const MapData& data) {
  // First and last piece of every feature (pieces of a feature are consecutive).
  std::vector<LaneIndex> first(data.lanes.size(), kNoLane), last(data.lanes.size(), kNoLane);
  for (const Lane& l : lanes_) {
    if (first[l.source] == kNoLane) first[l.source] = l.index;
    last[l.source] = l.index;
  }
  // Features by their from node: a feature's last piece leads into the first
  // piece of every feature that starts where it ends, at any angle and distance.
  std::unordered_map<std::string, std::vector<std::size_t>> starting_at;
  for (std::size_t f = 0; f < data.lanes.size(); ++f) {
    if (!data.lanes[f].from.empty()) starting_at[data.lanes[f].from].push_back(f);
  }
  for (std::size_t f = 0; f < data.lanes.size(); ++f) {
    if (data.lanes[f].to.empty()) continue;
    const auto it = starting_at.find(data.lanes[f].to);
    if (it == starting_at.end()) continue;
    for (const std::size_t g : it->second) link(last[f], first[g]);
  }
}

void RoadNetwork::find_reverse(const MapOptions& options) {
  const double dthr = options.reverse_distance;
  const double athr = options.reverse_angle_deg * kPi / 180.0;
  std::vector<LaneIndex> cand;
  for (const Lane& li : lanes_) {
    const K::Segment_2 si(K::Point_2(li.start.x, li.start.y), K::Point_2(li.end.x, li.end.y));
    for (const Point2 p : {li.start, li.end}) {
      cand.clear();
      tree_->in_box(p, dthr, cand);
      std::sort(cand.begin(), cand.end());
      cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
      double best = std::numeric_limits<double>::infinity();
      std::vector<std::pair<double, LaneIndex>> hits;
      for (LaneIndex j : cand) {
        if (j == li.index || contains(predecessors_[li.index], j) ||
            contains(successors_[li.index], j))
          continue;
        const Lane& lj = lanes_[j];
        if (!above(angle_between(li.heading, lj.heading), athr, kAngleTolerance)) continue;
        // Foot of the perpendicular inside L_j, closed interval, its ends within
        // the tolerance (docs/design.md §3.2, §3.15).
        const Projection foot = project(p, lj.start, lj.end);
        if (!(foot.length > 0) || !foot.inside()) continue;
        const double d = line_distance(p, lj.start, lj.end);
        if (!below(d, dthr)) continue;
        // Lanes that intersect or touch (within the tolerance) are not reverse.
        const K::Segment_2 sj(K::Point_2(lj.start.x, lj.start.y), K::Point_2(lj.end.x, lj.end.y));
        if (CGAL::squared_distance(si, sj) <= kLengthTolerance * kLengthTolerance) continue;
        hits.emplace_back(d, j);
        best = std::min(best, d);
      }
      // Ties keep every tied lane, so the result does not depend on feature order.
      for (const auto& [d, j] : hits) {
        if (!at_most(d, best)) continue;
        if (!contains(reverse_[li.index], j)) reverse_[li.index].push_back(j);
        if (!contains(reverse_[j], li.index)) reverse_[j].push_back(li.index);
      }
    }
  }
  for (std::size_t i = 0; i < reverse_.size(); ++i) {
    std::sort(reverse_[i].begin(), reverse_[i].end());
    for (LaneIndex j : reverse_[i])
      if (j > static_cast<LaneIndex>(i)) ++reverse_pairs_;
  }
}

void RoadNetwork::make_graph(const SegmentFree& segment_free) {
  // Built in place: assigning or swapping an adjacency_list copies it.
  graph_ = std::make_unique<LaneGraph>();
  LaneGraph& g = *graph_;
  for (std::size_t v = 0; v < 2 * lanes_.size(); ++v) boost::add_vertex(g);
  vertex_points_.resize(2 * lanes_.size());
  for (const Lane& l : lanes_) {
    vertex_points_[start_vertex(l.index)] = l.start;
    vertex_points_[end_vertex(l.index)] = l.end;
  }
  for (const Lane& l : lanes_) {
    if (l.usable())
      boost::add_edge(start_vertex(l.index), end_vertex(l.index), LaneEdge{l.cost, EdgeKind::kLane},
                      g);
  }
  for (const Lane& l : lanes_) {
    for (LaneIndex j : successors_[l.index]) {
      const Lane& lj = lanes_[j];
      if (!l.usable() || !lj.usable()) continue;
      if (!segment_free(l.end, lj.start)) continue;
      const double gap = detail::distance(l.end, lj.start);
      if (gap_along_lanes(l.index, j, gap, segment_free)) continue;
      max_gap_ = std::max(max_gap_, gap);
      boost::add_edge(end_vertex(l.index), start_vertex(j), LaneEdge{gap, EdgeKind::kGap}, g);
    }
  }
}

bool RoadNetwork::gap_along_lanes(LaneIndex i, LaneIndex j, double gap,
                                  const SegmentFree& segment_free) const {
  // Depth-first over successors, pruned at the gap's length: a short gap skips
  // few pieces (each at least kMinVertexGap long).
  constexpr int kMaxDepth = 16;
  const std::function<bool(LaneIndex, double, int)> walk = [&](LaneIndex u, double spent,
                                                               int depth) {
    for (LaneIndex k : successors_[u]) {
      const Lane& lk = lanes_[k];
      if (k == j || !lk.usable()) continue;
      const double before = spent + detail::distance(lanes_[u].end, lk.start) + lk.cost;
      if (!at_most(before, gap) || !segment_free(lanes_[u].end, lk.start)) continue;
      if (contains(successors_[k], j) && segment_free(lk.end, lanes_[j].start) &&
          at_most(before + detail::distance(lk.end, lanes_[j].start), gap))
        return true;
      if (depth < kMaxDepth && walk(k, before, depth + 1)) return true;
    }
    return false;
  };
  return walk(i, 0.0, 1);
}

LaneDistance RoadNetwork::distance_to(LaneIndex i, Point2 p) const {
  const Lane& l = lanes_[i];
  const double dx = l.end.x - l.start.x, dy = l.end.y - l.start.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - l.start.x) * dx + (p.y - l.start.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  LaneDistance out;
  out.lane = i;
  out.t = t;
  out.foot = t == 1.0 ? l.end : Point2{l.start.x + t * dx, l.start.y + t * dy};
  out.distance = detail::distance(p, out.foot);
  return out;
}

std::vector<LaneIndex> RoadNetwork::candidates(Point2 p, double radius) const {
  std::vector<LaneIndex> out;
  tree_->in_box(p, radius, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<LaneDistance> RoadNetwork::closest(Point2 p, double tie_tolerance) const {
  std::vector<LaneDistance> out;
  if (tree_->empty()) return out;
  const double dmin = distance_to(tree_->closest(p), p).distance;
  // The tree's closest point is exact up to rounding; re-rank candidates with our
  // own distance so ties are decided the same way everywhere.
  const auto cand = candidates(p, dmin + tie_tolerance + 1e-9);
  double best = std::numeric_limits<double>::infinity();
  for (LaneIndex j : cand) {
    out.push_back(distance_to(j, p));
    best = std::min(best, out.back().distance);
  }
  out.erase(
      std::remove_if(out.begin(), out.end(),
                     [&](const LaneDistance& d) { return d.distance > best + tie_tolerance; }),
      out.end());
  return out;
}

std::vector<LaneDistance> RoadNetwork::nearest(Point2 p, std::size_t k) const {
  std::vector<LaneDistance> out;
  if (tree_->empty() || k == 0) return out;
  double r = std::max(distance_to(tree_->closest(p), p).distance, 0.5);
  while (true) {
    out.clear();
    for (LaneIndex j : candidates(p, r)) {
      LaneDistance d = distance_to(j, p);
      if (d.distance <= r) out.push_back(d);
    }
    if (out.size() >= k || out.size() == lanes_.size() || r > 1e7) break;
    r *= 2;
  }
  std::sort(out.begin(), out.end(), [](const LaneDistance& a, const LaneDistance& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.lane < b.lane;
  });
  if (out.size() > k) {
    const double kth = out[k - 1].distance;
    std::size_t n = k;
    while (n < out.size() && at_most(out[n].distance, kth)) ++n;
    out.resize(n);
  }
  return out;
}

std::vector<LaneDistance> RoadNetwork::within(Point2 p, double radius) const {
  std::vector<LaneDistance> out;
  if (tree_->empty() || !(radius >= 0)) return out;
  for (LaneIndex j : candidates(p, radius)) {  // sorted by index
    const LaneDistance d = distance_to(j, p);
    if (at_most(d.distance, radius)) out.push_back(d);
  }
  return out;
}

double RoadNetwork::distance(Point2 p) const {
  if (tree_->empty()) return std::numeric_limits<double>::infinity();
  // Bounding candidates by the tree's answer keeps this exact under rounding.
  double best = std::numeric_limits<double>::infinity();
  const double d0 = distance_to(tree_->closest(p), p).distance;
  for (LaneIndex j : candidates(p, d0 + 1e-9)) best = std::min(best, distance_to(j, p).distance);
  return best;
}

}  // namespace laneplan::detail
