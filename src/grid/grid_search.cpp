#include "grid/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

#include "core/grid_walk.hpp"

namespace laneplan::detail {
namespace {

// The 8 neighbours: orthogonal first (diagonal == false), then diagonal. The order
// is part of the result: it decides ties between equal-cost parents.
struct Step {
  int dc;
  int dr;
  bool diagonal;
};
constexpr Step kSteps[8] = {{1, 0, false}, {-1, 0, false}, {0, 1, false}, {0, -1, false},
                            {1, 1, true},  {-1, 1, true},  {1, -1, true}, {-1, -1, true}};

/// A monotone priority queue on integer keys (Ahuja et al.'s radix heap): keys
/// pushed are never below the last key popped, which Dijkstra (and A* with a
/// consistent heuristic) guarantees. Amortised O(log C) per entry, with plain
/// vector appends instead of a heap's sift; entries of equal key pop in a fixed
/// order determined by the pushes, so results never depend on chance.
class RadixHeap {
 public:
  bool empty() const { return size_ == 0; }
  void push(GridCost key, std::int32_t cell) {
    buckets_[bucket(key)].emplace_back(key, cell);
    ++size_;
  }
  std::pair<GridCost, std::int32_t> pop() {
    if (buckets_[0].empty()) {
      std::size_t i = 1;
      while (buckets_[i].empty()) ++i;
      GridCost lo = kUnreached;
      for (const auto& e : buckets_[i]) lo = std::min(lo, e.first);
      last_ = lo;
      for (const auto& e : buckets_[i]) buckets_[bucket(e.first)].push_back(e);
      buckets_[i].clear();
    }
    const auto e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return e;
  }

 private:
  std::size_t bucket(GridCost key) const {
    const GridCost x = key ^ last_;
    return x == 0 ? 0 : 64 - static_cast<std::size_t>(__builtin_clzll(x));
  }
  std::vector<std::pair<GridCost, std::int32_t>> buckets_[65];
  GridCost last_ = 0;
  std::size_t size_ = 0;
};

void check_map(const PotentialMap& map) {
  if (map.width < 0 || map.height < 0 ||
      map.combined.size() != static_cast<std::size_t>(map.width) * map.height) {
    throw std::invalid_argument("grid search: combined layer size != width * height");
  }
}

void check_weight(double w) {
  if (!(w >= 0.0 && w <= 1000.0)) {
    throw std::invalid_argument("grid search: weight must be in [0, 1000]");
  }
}

/// Octile distance in cost units, a lower bound of every path's cost.
GridCost octile(int dc, int dr) {
  const auto a = static_cast<GridCost>(std::abs(dc)), b = static_cast<GridCost>(std::abs(dr));
  const GridCost lo = std::min(a, b), hi = std::max(a, b);
  return (hi - lo) * kCostScale + lo * kDiagonalUnits;
}

/// The search itself. `cost` and `parent` are sized n and initialised by the
/// caller (the maximum of Cost, -1); parent may be null. Cost is GridCost, or
/// uint32_t to halve the memory of a big grid: then a cost that does not fit
/// stops the search and it returns false.
template <typename Cost>
bool search(const PotentialMap& map, const std::vector<std::int32_t>& sources,
            const std::vector<std::int32_t>& targets, const StepCosts& steps, bool astar,
            Cost* cost, std::int32_t* parent) {
  constexpr GridCost kCostMax = std::numeric_limits<Cost>::max();
  const int width = map.width;
  const int height = map.height;
  const auto n = static_cast<std::int32_t>(map.combined.size());
  const std::uint16_t* const value = map.combined.data();
  std::int32_t offset[8];
  for (int s = 0; s < 8; ++s) offset[s] = kSteps[s].dr * width + kSteps[s].dc;

  // Targets still to settle; a per-cell flag so duplicates count once.
  std::vector<std::uint8_t> pending;
  std::size_t remaining = 0;
  std::int32_t only_target = -1;
  if (!targets.empty()) {
    pending.assign(n, 0);
    for (std::int32_t t : targets) {
      if (t < 0 || t >= n || value[t] == kLethal || pending[t]) continue;
      pending[t] = 1;
      ++remaining;
      only_target = t;
    }
    if (remaining == 0) {
      for (std::int32_t s : sources)
        if (s >= 0 && s < n && value[s] != kLethal) cost[s] = 0;
      return true;
    }
  }
  astar = astar && remaining == 1;
  const int tc = astar ? only_target % width : 0, tr = astar ? only_target / width : 0;
  auto h = [&](std::int32_t u) -> GridCost {
    return astar ? octile(u % width - tc, u / width - tr) : 0;
  };

  RadixHeap heap;
  for (std::int32_t s : sources) {
    if (s < 0 || s >= n || value[s] == kLethal || cost[s] == 0) continue;
    cost[s] = 0;
    heap.push(h(s), s);
  }
  while (!heap.empty()) {
    const auto [key, u] = heap.pop();
    const GridCost cu = cost[u];
    // Lazy deletion: an entry is pushed only on a strict improvement, so the entry
    // with key == cost[u] + h(u) is popped once, when u is settled; others are stale.
    if (key != cu + h(u)) continue;
    if (remaining > 0 && pending[u]) {
      pending[u] = 0;
      if (--remaining == 0) break;
    }
    const int c = u % width;
    const int r = u / width;
    const std::uint32_t pu = value[u];
    const bool inner = c > 0 && r > 0 && c + 1 < width && r + 1 < height;
    for (int s = 0; s < 8; ++s) {
      const Step& st = kSteps[s];
      if (!inner) {
        const int nc = c + st.dc, nr = r + st.dr;
        if (nc < 0 || nr < 0 || nc >= width || nr >= height) continue;
      }
      const std::int32_t v = u + offset[s];
      const std::uint32_t pv = value[v];
      if (pv == kLethal) continue;
      if (st.diagonal && (value[u + st.dc] == kLethal || value[u + st.dr * width] == kLethal)) {
        continue;  // would cut the corner of a lethal cell
      }
      const GridCost d = cu + steps.step(st.diagonal, pu + pv);
      if (d < cost[v]) {
        if (d >= kCostMax) return false;  // only a 32-bit Cost can get here
        cost[v] = static_cast<Cost>(d);
        if (parent) parent[v] = u;
        heap.push(d + h(v), v);
      }
    }
  }
  return true;
}

}  // namespace

StepCosts::StepCosts(double weight) {
  // weight <= 1000 keeps sum * per_potential below 2^17 * 2^42 = 2^59.
  for (int d = 0; d < 2; ++d)
    per_potential[d] = static_cast<std::uint64_t>(std::llround(
        base[d] * weight / (2.0 * static_cast<double>(kPotentialScale)) * 4294967296.0));
}

GridField grid_dijkstra(const PotentialMap& map, const std::vector<std::int32_t>& sources,
                        const std::vector<std::int32_t>& targets, const GridSearchOptions& options,
                        bool astar) {
  check_map(map);
  check_weight(options.weight);
  GridField field;
  field.unit = metres_per_unit(map.resolution);
  field.cost.assign(map.combined.size(), kUnreached);
  field.parent.assign(map.combined.size(), -1);
  search<GridCost>(map, sources, targets, StepCosts(options.weight), astar, field.cost.data(),
                   field.parent.data());
  return field;
}

std::vector<std::uint32_t> grid_field32(const PotentialMap& map, std::int32_t source,
                                        const GridSearchOptions& options) {
  check_map(map);
  check_weight(options.weight);
  const auto n = static_cast<std::int32_t>(map.combined.size());
  if (source < 0 || source >= n || map.combined[source] == kLethal) return {};
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> out(map.combined.size(), kMax32);
  if (search<std::uint32_t>(map, {source}, {}, StepCosts(options.weight), false, out.data(),
                            nullptr))
    return out;
  // Costs beyond 32 bits (a grid of many thousand cells a side): search wide, saturate.
  std::vector<GridCost> cost(map.combined.size(), kUnreached);
  search<GridCost>(map, {source}, {}, StepCosts(options.weight), false, cost.data(), nullptr);
  for (std::size_t i = 0; i < cost.size(); ++i)
    out[i] = static_cast<std::uint32_t>(std::min<GridCost>(cost[i], kMax32));
  return out;
}

GridPath grid_path(const PotentialMap& map, std::int32_t from, std::int32_t to,
                   const GridSearchOptions& options) {
  check_map(map);
  check_weight(options.weight);
  GridPath out;
  const auto n = static_cast<std::int32_t>(map.combined.size());
  if (from < 0 || to < 0 || from >= n || to >= n || map.combined[from] == kLethal ||
      map.combined[to] == kLethal)
    return out;
  const StepCosts steps(options.weight);
  // Costs only, no parents: the path is read back by descending from `to` (cells on
  // an optimal A* path are settled with exact costs, so the descent finds it).
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> cost(map.combined.size(), kMax32);
  if (search<std::uint32_t>(map, {to}, {from}, steps, true, cost.data(), nullptr)) {
    if (cost[from] == kMax32) return out;
    out.cells = descend_field(map, steps, cost, from);
    out.cost = cost[from];
    return out;
  }
  const GridField wide = grid_dijkstra(map, {from}, {to}, options, true);
  out.cells = extract_cells(wide, to);
  out.cost = wide.cost[to];
  return out;
}

std::int32_t cell_of(const PotentialMap& map, Point2 p) {
  if (map.width <= 0 || map.height <= 0 || !(map.resolution > 0.0)) return -1;
  const double fc = std::floor((p.x - map.origin.x) / map.resolution);
  const double fr = std::floor((p.y - map.origin.y) / map.resolution);
  // Comparisons are false for NaN, so NaN falls through to -1.
  if (!(fc >= 0.0 && fr >= 0.0 && fc < map.width && fr < map.height)) return -1;
  return static_cast<std::int32_t>(map.index(static_cast<int>(fc), static_cast<int>(fr)));
}

std::vector<std::int32_t> extract_cells(const GridField& field, std::int32_t target) {
  std::vector<std::int32_t> path;
  const auto n = static_cast<std::int32_t>(field.cost.size());
  if (target < 0 || target >= n || field.parent.size() != field.cost.size() ||
      field.cost[target] == kUnreached) {
    return path;
  }
  // Parents form a tree rooted at the sources; the bound only guards a corrupt field.
  for (std::int32_t u = target; u != -1 && static_cast<std::int32_t>(path.size()) <= n;
       u = field.parent[u]) {
    path.push_back(u);
  }
  if (static_cast<std::int32_t>(path.size()) > n) return {};
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::int32_t> descend_field(const PotentialMap& map, const StepCosts& steps,
                                        const std::vector<std::uint32_t>& field,
                                        std::int32_t from) {
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  const auto n = static_cast<std::int32_t>(map.combined.size());
  std::vector<std::int32_t> path;
  if (field.size() != map.combined.size() || from < 0 || from >= n || field[from] == kMax32)
    return path;
  const std::uint16_t* const value = map.combined.data();
  std::int32_t u = from;
  path.push_back(u);
  // Each step strictly lowers the cost (steps cost >= kCostScale), so the walk
  // ends within cost / kCostScale steps; the bound guards a corrupt field.
  while (field[u] != 0 && static_cast<std::int32_t>(path.size()) <= n) {
    const int c = u % map.width, r = u / map.width;
    std::int32_t next = -1;
    for (const Step& st : kSteps) {
      const int nc = c + st.dc, nr = r + st.dr;
      if (!map.in_bounds(nc, nr)) continue;
      const auto v = static_cast<std::int32_t>(map.index(nc, nr));
      if (value[v] == kLethal || field[v] == kMax32) continue;
      if (st.diagonal && (value[map.index(nc, r)] == kLethal || value[map.index(c, nr)] == kLethal))
        continue;
      if (static_cast<GridCost>(field[v]) + steps.step(st.diagonal, value[u] + value[v]) ==
          field[u]) {
        next = v;
        break;
      }
    }
    if (next < 0) return {};  // not a field of this map and weight
    u = next;
    path.push_back(u);
  }
  if (field[u] != 0) return {};
  return path;
}

namespace {

/// walk_segment on a potential map, with cell indices.
template <typename Visit>
bool walk_cells(const PotentialMap& map, Point2 a, Point2 b, Visit&& visit) {
  return walk_segment(map.width, map.height, map.origin, map.resolution, a, b,
                      [&](int c, int r, double len) {
                        return visit(static_cast<std::int32_t>(map.index(c, r)), len);
                      });
}

}  // namespace

bool segment_passable(const PotentialMap& map, Point2 a, Point2 b) {
  if (map.combined.size() != static_cast<std::size_t>(map.width) * map.height) return false;
  return walk_cells(map, a, b, [&](std::int32_t i, double) { return map.combined[i] != kLethal; });
}

double segment_cost(const PotentialMap& map, Point2 a, Point2 b, double weight) {
  double cost = 0.0;
  const double k = weight / static_cast<double>(kPotentialScale);
  const bool ok = walk_cells(map, a, b, [&](std::int32_t i, double len) {
    const std::uint16_t p = map.combined[i];
    if (p == kLethal) return false;
    cost += len * (1.0 + k * p);
    return true;
  });
  return ok ? cost : std::numeric_limits<double>::infinity();
}

}  // namespace laneplan::detail
