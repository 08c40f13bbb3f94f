#include "grid/grid_search.hpp"

#include "core/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

#include "core/grid_walk.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan::detail {
namespace {

// The 16 neighbours: orthogonal first, then diagonal, then the knight's moves.
// The order is part of the result: it decides ties between equal-cost parents.
// A diagonal passes two corner cells and a knight's move crosses two middle cells
// (a quarter of its length in each of its four), all of them among u's 8
// neighbours: m1 and m2 index them in this table (-1 for an orthogonal step).
struct Step {
  int dc;
  int dr;
  StepKind kind;
  int m1, m2;
};
constexpr int kStepCount = 16;
constexpr Step kSteps[kStepCount] = {
    {1, 0, StepKind::kOrthogonal, -1, -1}, {-1, 0, StepKind::kOrthogonal, -1, -1},
    {0, 1, StepKind::kOrthogonal, -1, -1}, {0, -1, StepKind::kOrthogonal, -1, -1},
    {1, 1, StepKind::kDiagonal, 0, 2},     {-1, 1, StepKind::kDiagonal, 1, 2},
    {1, -1, StepKind::kDiagonal, 0, 3},    {-1, -1, StepKind::kDiagonal, 1, 3},
    {2, 1, StepKind::kKnight, 0, 4},       {-2, 1, StepKind::kKnight, 1, 5},
    {2, -1, StepKind::kKnight, 0, 6},      {-2, -1, StepKind::kKnight, 1, 7},
    {1, 2, StepKind::kKnight, 2, 4},       {-1, 2, StepKind::kKnight, 2, 5},
    {1, -2, StepKind::kKnight, 3, 6},      {-1, -2, StepKind::kKnight, 3, 7}};

/// The table's middle cells are the ones its geometry says (checked at compile time).
constexpr bool middles_match() {
  for (const Step& st : kSteps) {
    if (st.kind == StepKind::kOrthogonal) continue;
    const Step a = kSteps[st.m1], b = kSteps[st.m2];
    const bool knight = st.kind == StepKind::kKnight;
    // A diagonal's corners are its two orthogonal parts; a knight's middle cells
    // are the orthogonal and the diagonal step towards it.
    if (!knight && !(a.dc == st.dc && a.dr == 0 && b.dc == 0 && b.dr == st.dr)) return false;
    if (knight && (a.kind != StepKind::kOrthogonal || b.kind != StepKind::kDiagonal)) return false;
    if (knight && !(b.dc + a.dc == st.dc && b.dr + a.dr == st.dr)) return false;
  }
  return true;
}
static_assert(middles_match(), "kSteps' middle cells");

/// The values of u's 16 neighbours in kSteps order, kLethal off the grid: each
/// read once per settled cell, as the diagonals and knight's moves share them.
template <typename Access>
void neighbour_values(const Access& g, std::int32_t u, int c, int r, const std::int32_t* offset,
                      std::uint32_t* out) {
  const int w = g.frame.width, h = g.frame.height;
  const bool inner = c > 1 && r > 1 && c + 2 < w && r + 2 < h;
  for (int s = 0; s < kStepCount; ++s) {
    const int nc = c + kSteps[s].dc, nr = r + kSteps[s].dr;
    const bool in = inner || (nc >= 0 && nr >= 0 && nc < w && nr < h);
    out[s] = in ? g.value(u + offset[s], nc, nr) : kLethal;
  }
}

/// The potential sum step s from a cell of value pu is charged for, given its
/// neighbours' values nb, or -1 when the step is closed: its target lethal, a
/// diagonal past a lethal corner cell, a knight's move across a lethal cell.
inline std::int64_t step_sum(int s, std::uint32_t pu, const std::uint32_t* nb) {
  const Step& st = kSteps[s];
  const std::uint32_t pv = nb[s];
  if (pv == kLethal) return -1;
  if (st.kind == StepKind::kOrthogonal) return pu + pv;
  const std::uint32_t a = nb[st.m1], b = nb[st.m2];
  if (a == kLethal || b == kLethal) return -1;
  return st.kind == StepKind::kDiagonal ? pu + pv : pu + pv + a + b;
}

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
  const GridFrame& f = map.frame();
  if (f.width < 0 || f.height < 0 ||
      combined_cells(map).size() != static_cast<std::size_t>(f.width) * f.height) {
    throw std::invalid_argument("grid search: combined layer size != width * height");
  }
}

void check_map(const TiledGrid& map) {
  if (map.combined.width() != map.frame.width || map.combined.height() != map.frame.height)
    throw std::invalid_argument("grid search: combined layer size != width * height");
}

void check_weight(double w) {
  if (!(w >= 0.0 && w <= 1000.0)) {
    throw std::invalid_argument("grid search: weight must be in [0, 1000]");
  }
}

/// The cost of the cheapest obstacle-free 16-connected path over (dc, dr) cells
/// with no potential: orthogonal and knight's moves up to the knight's
/// direction, diagonal and knight's moves beyond (the step lengths are convex:
/// a knight costs less than an orthogonal plus a diagonal). A lower bound of
/// every path's cost and consistent with the steps: A*'s heuristic.
GridCost lattice_distance(int dc, int dr) {
  const auto a = static_cast<GridCost>(std::abs(dc)), b = static_cast<GridCost>(std::abs(dr));
  const GridCost hi = std::max(a, b), lo = std::min(a, b);
  if (hi >= 2 * lo) return (hi - 2 * lo) * kCostScale + lo * kKnightUnits;
  return (2 * lo - hi) * kDiagonalUnits + (hi - lo) * kKnightUnits;
}

// Per-cell arrays of a search, addressed by cell index and by column and row: a
// dense grid uses the index, a tiled one the column and row (no width * height
// array on a whole-map grid: only the tiles a search touches are allocated).
template <typename T>
struct DenseStore {
  std::vector<T> v;
  DenseStore(std::size_t n, T fill) : v(n, fill) {}
  T get(std::int32_t i, int, int) const { return v[i]; }
  void set(std::int32_t i, int, int, T x) { v[i] = x; }
};

template <typename T>
struct TiledStore {
  TiledRaster<T> t;
  TiledStore(int w, int h, T fill) : t(w, h, fill) {}
  T get(std::int32_t, int c, int r) const { return t.get(c, r); }
  void set(std::int32_t, int c, int r, T x) { t.set(c, r, x); }
};

/// The combined layer of a map and the per-cell stores that fit it.
struct DenseAccess {
  const GridFrame& frame;
  const std::vector<std::uint16_t>& combined;
  std::uint16_t value(std::int32_t i, int, int) const { return combined[i]; }
  std::int32_t cells() const { return static_cast<std::int32_t>(combined.size()); }
  /// `used` false: a store that is never read (no allocation).
  template <typename T>
  DenseStore<T> store(T fill, bool used = true) const {
    return DenseStore<T>(used ? combined.size() : 0, fill);
  }
};

struct TiledAccess {
  const GridFrame& frame;
  const TiledRaster<std::uint16_t>& combined;
  std::uint16_t value(std::int32_t, int c, int r) const { return combined.get(c, r); }
  std::int32_t cells() const {
    return static_cast<std::int32_t>(static_cast<std::int64_t>(frame.width) * frame.height);
  }
  template <typename T>
  TiledStore<T> store(T fill, bool used = true) const {
    return used ? TiledStore<T>(frame.width, frame.height, fill) : TiledStore<T>(0, 0, fill);
  }
};

/// Cells up to which a tiled map is searched on a dense copy of its cells (the
/// demo's 3.84 M cells: 7.7 MB, copied tile by tile in about a millisecond): a
/// search reads and writes every cell it settles and its neighbours several
/// times, and a tile lookup on each costs more than the copy.
constexpr std::int64_t kDenseSearchCells = std::int64_t{1} << 24;

/// The tiled grid as a PotentialMap with only `combined` filled.
PotentialMap dense_copy(const TiledGrid& g) {
  PotentialMap m = PotentialMapAccess::make(0, g.id, g.frame);
  std::vector<std::uint16_t>& combined = PotentialMapAccess::combined(m);
  combined.resize(g.frame.cell_count());
  for (std::size_t t = 0; t < g.combined.tile_count(); ++t) {
    int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
    g.combined.tile_box(t, c0, r0, c1, r1);
    for (int r = r0; r < r1; ++r) {  // [c0, c1) x [r0, r1)
      std::uint16_t* line = combined.data() + g.frame.index(0, r);
      if (!g.combined.dense(t)) {
        std::fill(line + c0, line + c1, g.combined.fill(t));
        continue;
      }
      const std::uint16_t* src = g.combined.tile(t) + TiledRaster<std::uint16_t>::offset(c0, r);
      std::copy(src, src + (c1 - c0), line + c0);
    }
  }
  return m;
}

DenseAccess access(const PotentialMap& map) { return {map.frame(), combined_cells(map)}; }
TiledAccess access(const TiledGrid& map) { return {map.frame, map.combined}; }

/// The search itself. `cost` and `parent` hold the maximum of Cost and -1;
/// parent may be null. Cost is GridCost, or uint32_t to halve the memory of a big
/// grid: then a cost that does not fit stops the search and it returns false.
template <typename Cost, typename Access, typename CostStore, typename ParentStore>
bool search(const Access& g, const std::vector<std::int32_t>& sources,
            const std::vector<std::int32_t>& targets, const StepCosts& steps, bool astar,
            CostStore& cost, ParentStore* parent, GridCost bound = kUnreached) {
  constexpr GridCost kCostMax = std::numeric_limits<Cost>::max();
  const int width = g.frame.width;
  const std::int32_t n = g.cells();
  const auto value = [&](std::int32_t i) { return g.value(i, i % width, i / width); };
  std::int32_t offset[kStepCount];
  for (int s = 0; s < kStepCount; ++s) offset[s] = kSteps[s].dr * width + kSteps[s].dc;

  // Targets still to settle; a per-cell flag so duplicates count once.
  auto pending = g.template store<std::uint8_t>(0, !targets.empty());
  std::size_t remaining = 0;
  std::int32_t only_target = -1;
  if (!targets.empty()) {
    for (std::int32_t t : targets) {
      if (t < 0 || t >= n || value(t) == kLethal || pending.get(t, t % width, t / width)) continue;
      pending.set(t, t % width, t / width, 1);
      ++remaining;
      only_target = t;
    }
    if (remaining == 0) {
      for (std::int32_t s : sources)
        if (s >= 0 && s < n && value(s) != kLethal) cost.set(s, s % width, s / width, 0);
      return true;
    }
  }
  astar = astar && remaining == 1;
  const int tc = astar ? only_target % width : 0, tr = astar ? only_target / width : 0;
  auto h = [&](std::int32_t u) -> GridCost {
    return astar ? lattice_distance(u % width - tc, u / width - tr) : 0;
  };

  RadixHeap heap;
  for (std::int32_t s : sources) {
    if (s < 0 || s >= n || value(s) == kLethal || cost.get(s, s % width, s / width) == 0) continue;
    cost.set(s, s % width, s / width, 0);
    heap.push(h(s), s);
  }
  while (!heap.empty()) {
    const auto [key, u] = heap.pop();
    const int c = u % width;
    const int r = u / width;
    const GridCost cu = cost.get(u, c, r);
    // Lazy deletion: an entry is pushed only on a strict improvement, so the entry
    // with key == cost[u] + h(u) is popped once, when u is settled; others are stale.
    if (key != cu + h(u)) continue;
    // Keys pop in order and bound every path through u from below: none is left
    // within the bound, and a target not settled yet is not reached.
    if (key > bound) {
      for (std::int32_t t : targets)
        if (t >= 0 && t < n && pending.get(t, t % width, t / width))
          cost.set(t, t % width, t / width, static_cast<Cost>(kCostMax));
      break;
    }
    if (remaining > 0 && pending.get(u, c, r)) {
      pending.set(u, c, r, 0);
      if (--remaining == 0) break;
    }
    const std::uint32_t pu = g.value(u, c, r);
    std::uint32_t nb[kStepCount];
    neighbour_values(g, u, c, r, offset, nb);
    for (int s = 0; s < kStepCount; ++s) {
      const std::int64_t sum = step_sum(s, pu, nb);
      if (sum < 0) continue;
      const Step& st = kSteps[s];
      const int nc = c + st.dc, nr = r + st.dr;
      const std::int32_t v = u + offset[s];
      const GridCost d = cu + steps.step(st.kind, static_cast<std::uint32_t>(sum));
      if (d < cost.get(v, nc, nr)) {
        if (d >= kCostMax) return false;  // only a 32-bit Cost can get here
        cost.set(v, nc, nr, static_cast<Cost>(d));
        if (parent) parent->set(v, nc, nr, u);
        heap.push(d + h(v), v);
      }
    }
  }
  return true;
}

/// descend_field on any map and field store.
template <typename Access, typename Field>
std::vector<std::int32_t> descend(const Access& g, const StepCosts& steps, const Field& field,
                                  std::int32_t from) {
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  const int w = g.frame.width;
  const auto at = [&](const auto& f, std::int32_t i) { return f.get(i, i % w, i / w); };
  const std::int32_t n = g.cells();
  std::int32_t offset[kStepCount];
  for (int s = 0; s < kStepCount; ++s) offset[s] = kSteps[s].dr * w + kSteps[s].dc;
  std::vector<std::int32_t> path;
  if (from < 0 || from >= n || at(field, from) == kMax32) return path;
  std::int32_t u = from;
  path.push_back(u);
  // Each step strictly lowers the cost (steps cost >= kCostScale), so the walk
  // ends within cost / kCostScale steps; the bound guards a corrupt field.
  std::uint32_t fu = at(field, u);
  while (fu != 0 && static_cast<std::int32_t>(path.size()) <= n) {
    const int c = u % w, r = u / w;
    const std::uint16_t pu = g.value(u, c, r);
    std::uint32_t nb[kStepCount];
    neighbour_values(g, u, c, r, offset, nb);
    std::int32_t next = -1;
    std::uint32_t fnext = 0;
    for (int s = 0; s < kStepCount; ++s) {
      const std::int64_t sum = step_sum(s, pu, nb);
      if (sum < 0) continue;
      const Step& st = kSteps[s];
      const int nc = c + st.dc, nr = r + st.dr;
      const std::int32_t v = u + offset[s];
      const std::uint32_t fv = field.get(v, nc, nr);
      if (fv == kMax32) continue;
      if (static_cast<GridCost>(fv) + steps.step(st.kind, static_cast<std::uint32_t>(sum)) == fu) {
        next = v;
        fnext = fv;
        break;
      }
    }
    if (next < 0) return {};  // not a field of this map and weight
    u = next;
    fu = fnext;
    path.push_back(u);
  }
  if (fu != 0) return {};
  return path;
}

/// A stored field (a vector) seen as a store.
struct FieldView {
  const std::vector<std::uint32_t>& v;
  std::uint32_t get(std::int32_t i, int, int) const { return v[i]; }
};

/// grid_path on either kind of map, through `g`: access(map) or TiledDenseAccess.
template <typename Map, typename Access>
GridPath path_with(const Map& map, const Access& g, std::int32_t from, std::int32_t to,
                   const GridSearchOptions& options) {
  check_map(map);
  check_weight(options.weight);
  GridPath out;
  const std::int32_t n = g.cells();
  const int w = g.frame.width;
  const auto value = [&](std::int32_t i) { return g.value(i, i % w, i / w); };
  if (from < 0 || to < 0 || from >= n || to >= n || value(from) == kLethal || value(to) == kLethal)
    return out;
  const StepCosts steps(options.weight);
  // Costs only, no parents: the path is read back by descending from `to` (cells on
  // an optimal A* path are settled with exact costs, so the descent finds it).
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  {
    auto cost = g.template store<std::uint32_t>(kMax32);
    decltype(g.template store<std::int32_t>(-1))* no_parent = nullptr;
    if (search<std::uint32_t>(g, {to}, {from}, steps, true, cost, no_parent, options.max_cost)) {
      const std::uint32_t cf = cost.get(from, from % w, from / w);
      if (cf == kMax32) return out;
      out.cells = descend(g, steps, cost, from);
      out.cost = cf;
      return out;
    }
  }
  // Costs beyond 32 bits: a wide search with parents.
  auto cost = g.template store<GridCost>(kUnreached);
  auto parent = g.template store<std::int32_t>(-1);
  search<GridCost>(g, {from}, {to}, steps, true, cost, &parent, options.max_cost);
  out.cost = cost.get(to, to % w, to / w);
  if (out.cost == kUnreached) return out;
  for (std::int32_t u = to; u != -1 && static_cast<std::int32_t>(out.cells.size()) <= n;
       u = parent.get(u, u % w, u / w))
    out.cells.push_back(u);
  std::reverse(out.cells.begin(), out.cells.end());
  return out;
}

}  // namespace

StepCosts::StepCosts(double weight) {
  // weight <= 1000 keeps sum * per_potential below 2^18 * 2^42 = 2^60. A knight's
  // sum holds four cells, the others two.
  for (int k = 0; k < 3; ++k) {
    const double cells = k == 2 ? 4.0 : 2.0;
    per_potential[k] = static_cast<std::uint64_t>(std::llround(
        base[k] * weight / (cells * static_cast<double>(kPotentialScale)) * 4294967296.0));
  }
}

GridField grid_dijkstra(const PotentialMap& map, const std::vector<std::int32_t>& sources,
                        const std::vector<std::int32_t>& targets, const GridSearchOptions& options,
                        bool astar) {
  check_map(map);
  check_weight(options.weight);
  GridField field;
  field.unit = metres_per_unit(map.frame().resolution);
  const std::size_t n = combined_cells(map).size();
  DenseStore<GridCost> cost(n, kUnreached);
  DenseStore<std::int32_t> parent(n, -1);
  search<GridCost>(access(map), sources, targets, StepCosts(options.weight), astar, cost, &parent);
  field.cost = std::move(cost.v);
  field.parent = std::move(parent.v);
  return field;
}

std::vector<std::uint32_t> grid_field32(const PotentialMap& map, std::int32_t source,
                                        const GridSearchOptions& options) {
  check_map(map);
  check_weight(options.weight);
  const std::vector<std::uint16_t>& combined = combined_cells(map);
  const auto n = static_cast<std::int32_t>(combined.size());
  if (source < 0 || source >= n || combined[source] == kLethal) return {};
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  DenseStore<std::uint32_t> out(combined.size(), kMax32);
  DenseStore<std::int32_t>* no_parent = nullptr;
  if (search<std::uint32_t>(access(map), {source}, {}, StepCosts(options.weight), false, out,
                            no_parent))
    return std::move(out.v);
  // Costs beyond 32 bits (a grid of many thousand cells a side): search wide, saturate.
  DenseStore<GridCost> cost(combined.size(), kUnreached);
  search<GridCost>(access(map), {source}, {}, StepCosts(options.weight), false, cost, no_parent);
  for (std::size_t i = 0; i < cost.v.size(); ++i)
    out.v[i] = static_cast<std::uint32_t>(std::min<GridCost>(cost.v[i], kMax32));
  return std::move(out.v);
}

GridPath grid_path(const PotentialMap& map, std::int32_t from, std::int32_t to,
                   const GridSearchOptions& options) {
  return path_with(map, access(map), from, to, options);
}

GridPath grid_path(const TiledGrid& map, std::int32_t from, std::int32_t to,
                   const GridSearchOptions& options) {
  if (static_cast<std::int64_t>(map.frame.width) * map.frame.height <= kDenseSearchCells) {
    const PotentialMap dense = dense_copy(map);
    return path_with(dense, access(dense), from, to, options);
  }
  return path_with(map, access(map), from, to, options);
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
  if (field.size() != combined_cells(map).size()) return {};
  return descend(access(map), steps, FieldView{field}, from);
}

namespace {

std::uint16_t value_at(const PotentialMap& map, int c, int r) { return map.combined(c, r); }
std::uint16_t value_at(const TiledGrid& map, int c, int r) { return map.combined.get(c, r); }

bool sized(const PotentialMap& map) {
  const GridFrame& f = map.frame();
  return combined_cells(map).size() == static_cast<std::size_t>(f.width) * f.height;
}
bool sized(const TiledGrid& map) {
  return map.combined.width() == map.frame.width && map.combined.height() == map.frame.height;
}

/// walk_segment on a map, with the value of each cell.
template <typename Map, typename Visit>
bool walk_values(const Map& map, Point2 a, Point2 b, Visit&& visit) {
  return walk_segment(frame_of(map), a, b,
                      [&](int c, int r, double len) { return visit(value_at(map, c, r), len); });
}

template <typename Map>
bool passable_on(const Map& map, Point2 a, Point2 b) {
  if (!sized(map)) return false;
  return walk_values(map, a, b, [&](std::uint16_t p, double) { return p != kLethal; });
}

template <typename Map>
double cost_on(const Map& map, Point2 a, Point2 b, double weight) {
  double cost = 0.0;
  const double k = weight / static_cast<double>(kPotentialScale);
  const bool ok = walk_values(map, a, b, [&](std::uint16_t p, double len) {
    if (p == kLethal) return false;
    cost += len * (1.0 + k * p);
    return true;
  });
  return ok ? cost : std::numeric_limits<double>::infinity();
}

template <typename Map>
std::int32_t cell_on(const Map& map, Point2 p) {
  const GridFrame& f = frame_of(map);
  if (f.width <= 0 || f.height <= 0 || !(f.resolution > 0.0)) return -1;
  const double fc = cell_index(p.x, f.origin.x, f.resolution);
  const double fr = cell_index(p.y, f.origin.y, f.resolution);
  // Comparisons are false for NaN, so NaN falls through to -1.
  if (!(fc >= 0.0 && fr >= 0.0 && fc < f.width && fr < f.height)) return -1;
  return static_cast<std::int32_t>(f.index(static_cast<int>(fc), static_cast<int>(fr)));
}

}  // namespace

bool segment_passable(const PotentialMap& map, Point2 a, Point2 b) {
  return passable_on(map, a, b);
}
bool segment_passable(const TiledGrid& map, Point2 a, Point2 b) { return passable_on(map, a, b); }

double segment_cost(const PotentialMap& map, Point2 a, Point2 b, double weight) {
  return cost_on(map, a, b, weight);
}
double segment_cost(const TiledGrid& map, Point2 a, Point2 b, double weight) {
  return cost_on(map, a, b, weight);
}

std::int32_t cell_of(const PotentialMap& map, Point2 p) { return cell_on(map, p); }
std::int32_t cell_of(const TiledGrid& map, Point2 p) { return cell_on(map, p); }

}  // namespace laneplan::detail
