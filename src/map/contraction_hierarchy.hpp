// A contraction hierarchy over the lane graph (docs/design.md §3.6): every
// vertex gets a rank; a shortcut u -> x through a contracted v keeps the
// distance of u -> v -> x whenever no other path of the graph is as short. A
// query then searches upwards only, from both ends, and meets at the highest
// vertex of the optimal path. Plain vectors in compressed rows; no Boost here.
#pragma once

#include <cstdint>
#include <vector>

#include "map/road_network.hpp"

namespace laneplan::detail {

class ContractionHierarchy {
 public:
  /// One arc of a search: to `head`, through hierarchy edge `edge`.
  struct Arc {
    std::uint32_t head = 0;
    std::uint32_t edge = 0;
    double weight = 0.0;
  };
  /// A lane-graph edge (children -1) or a shortcut of two edges, first then second.
  struct Edge {
    std::uint32_t from = 0, to = 0;
    double weight = 0.0;
    std::int32_t first = -1, second = -1;
  };
  /// A view of one vertex's arcs.
  struct Arcs {
    const Arc* first;
    const Arc* last;
    const Arc* begin() const { return first; }
    const Arc* end() const { return last; }
  };

  ContractionHierarchy() = default;
  /// Contracts every vertex of g (edges of the same two vertices keep the
  /// cheapest). Deterministic: the same graph gives the same hierarchy.
  explicit ContractionHierarchy(const LaneGraph& g);

  std::size_t vertex_count() const { return rank_.size(); }
  std::size_t edge_count() const { return edges_.size(); }
  std::size_t shortcut_count() const { return shortcuts_; }
  /// Position of v in the contraction order, 0 first.
  std::uint32_t rank(std::uint32_t v) const { return rank_[v]; }
  /// Arcs v -> head with rank(head) > rank(v): the forward search.
  Arcs up(std::uint32_t v) const { return {&up_[up_first_[v]], &up_[0] + up_first_[v + 1]}; }
  /// Edges head -> v with rank(head) > rank(v), as arcs v -> head: the backward search.
  Arcs down(std::uint32_t v) const {
    return {&down_[down_first_[v]], &down_[0] + down_first_[v + 1]};
  }
  const Edge& edge(std::uint32_t e) const { return edges_[e]; }
  /// Appends to out the lane-graph edges of hierarchy edge e, in driving order.
  void unpack(std::uint32_t e, std::vector<std::uint32_t>& out) const;
  /// Bytes held by the hierarchy's arrays.
  std::size_t bytes() const;

 private:
  friend class HierarchyBuilder;
  std::vector<std::uint32_t> rank_;
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> up_first_, down_first_;
  std::vector<Arc> up_, down_;
  std::size_t shortcuts_ = 0;
};

}  // namespace laneplan::detail
