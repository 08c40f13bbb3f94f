// RoadNetwork: two-node lanes, Eq. (2) connections, Alg. 1 reverse lanes (with
// the corrections of docs/design.md §3.2), the lane graph (Boost.Graph, declared in
// map/lane_graph.hpp) and an AABB tree of lane segments (CGAL, hidden in
// road_network.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::detail {

/// Vertices 2i and 2i+1 are the start and end node of lane i. Edges: lane
/// start -> end (usable lanes only, weight = the lane's cost) and lane end ->
/// successor start (weight = gap length).
/// What an edge of the lane graph stands for.
enum class EdgeKind : std::uint8_t {
  kLane,  ///< start(i) -> end(i): along lane i
  kGap,   ///< end(i) -> start(j): the connection gap into successor j (Eq. 2 or nodes)
};

struct LaneEdge {
  double weight = 0.0;  ///< lane: Lane::cost; gap: metres
  EdgeKind kind = EdgeKind::kLane;
};

struct LaneGraph;  // map/lane_graph.hpp
/// A vertex of the lane graph (its vertex_descriptor; lane_graph.hpp checks it).
using GraphVertex = std::size_t;

inline GraphVertex start_vertex(LaneIndex i) { return 2 * static_cast<GraphVertex>(i); }
inline GraphVertex end_vertex(LaneIndex i) { return 2 * static_cast<GraphVertex>(i) + 1; }
inline LaneIndex lane_of(GraphVertex v) { return static_cast<LaneIndex>(v / 2); }
inline bool is_end_vertex(GraphVertex v) { return (v & 1U) != 0; }

class LaneTree;              // CGAL AABB tree of lane segments
class ContractionHierarchy;  // map/contraction_hierarchy.hpp

/// True when the straight segment is clear of lethal cells.
using SegmentFree = std::function<bool(Point2, Point2)>;

class RoadNetwork {
 public:
  /// Throws MapError for a lane with fewer than 2 distinct vertices, a cost that
  /// is not finite and > 0, or (connect = nodes) a lane without from or to.
  RoadNetwork(const MapData& data, const MapOptions& options, const SegmentFree& segment_free);
  ~RoadNetwork();
  // Held behind a pointer by Map; not copied or moved (Boost.Graph's
  // adjacency_list copies on assignment).
  RoadNetwork(const RoadNetwork&) = delete;
  RoadNetwork& operator=(const RoadNetwork&) = delete;

  const std::vector<Lane>& lanes() const { return lanes_; }
  const std::vector<LaneIndex>& successors(LaneIndex i) const { return successors_[i]; }
  const std::vector<LaneIndex>& predecessors(LaneIndex i) const { return predecessors_[i]; }
  const std::vector<LaneIndex>& reverse(LaneIndex i) const { return reverse_[i]; }
  const LaneGraph& graph() const { return *graph_; }
  /// The contraction hierarchy of graph(), built with it.
  const ContractionHierarchy& hierarchy() const { return *hierarchy_; }
  /// Position of every graph vertex (lane start and end nodes), by vertex id.
  const std::vector<Point2>& vertex_points() const { return vertex_points_; }
  std::size_t connection_count() const { return connections_; }
  std::size_t reverse_pair_count() const { return reverse_pairs_; }
  /// The smallest cost per metre of any usable lane, capped at 1 (gaps and cuts
  /// cost 1 per metre): scales the straight-line A* heuristic so that it stays
  /// admissible. 1 when no lane is usable.
  double min_cost_per_metre() const { return min_cost_per_metre_; }
  /// The longest connection gap of the graph, metres (0 when none): a gap that
  /// comes near a point starts at a lane end no farther than this from it.
  double max_gap() const { return max_gap_; }

  std::vector<LaneDistance> closest(Point2 p, double tie_tolerance) const;
  std::vector<LaneDistance> nearest(Point2 p, std::size_t k) const;
  std::vector<LaneDistance> within(Point2 p, double radius) const;
  double distance(Point2 p) const;
  /// Exact distance and foot of p on lane i.
  LaneDistance distance_to(LaneIndex i, Point2 p) const;

 private:
  void make_lanes(const MapData& data, const MapOptions& options, const SegmentFree& segment_free);
  void connect(const MapData& data, const MapOptions& options);
  void connect_by_geometry(const MapOptions& options);
  void connect_by_nodes(const MapData& data);
  void link(LaneIndex i, LaneIndex j);
  void find_reverse(const MapOptions& options);
  void make_graph(const SegmentFree& segment_free);
  /// True when usable lanes from lane i's end to lane j's start, through their
  /// connections, cost no more than the gap between them (within the geometry
  /// tolerance): the gap only duplicates them (pieces shorter than d_min), so the
  /// graph leaves it out and a route lists every piece it drives.
  bool gap_along_lanes(LaneIndex i, LaneIndex j, double gap, const SegmentFree& segment_free) const;
  /// Lanes whose segment comes within radius of p (a superset, from the AABB tree).
  std::vector<LaneIndex> candidates(Point2 p, double radius) const;

  std::vector<Lane> lanes_;
  std::vector<std::vector<LaneIndex>> successors_, predecessors_, reverse_;
  std::unique_ptr<LaneGraph> graph_;
  std::vector<Point2> vertex_points_;
  std::unique_ptr<LaneTree> tree_;
  std::unique_ptr<ContractionHierarchy> hierarchy_;
  std::size_t connections_ = 0;
  std::size_t reverse_pairs_ = 0;
  double min_cost_per_metre_ = 1.0;
  double max_gap_ = 0.0;
};

}  // namespace laneplan::detail
