#include "grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace laneplan::detail {
namespace {

struct HeapEntry {
  double cost;
  std::int32_t cell;
  // Ties by cell index so the order of settling (and so every parent) is fully
  // determined by the map, never by heap internals.
  bool operator>(const HeapEntry& o) const {
    return cost > o.cost || (cost == o.cost && cell > o.cell);
  }
};

// The 8 neighbours: orthogonal first (diagonal == false), then diagonal.
struct Step {
  int dc;
  int dr;
  bool diagonal;
};
constexpr Step kSteps[8] = {{1, 0, false}, {-1, 0, false}, {0, 1, false}, {0, -1, false},
                            {1, 1, true},  {-1, 1, true},  {1, -1, true}, {-1, -1, true}};

}  // namespace

GridField grid_dijkstra(const PotentialMap& map, const std::vector<std::int32_t>& sources,
                        const std::vector<std::int32_t>& targets,
                        const GridSearchOptions& options) {
  const int width = map.width;
  const int height = map.height;
  if (width < 0 || height < 0 ||
      map.combined.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("grid_dijkstra: combined layer size != width * height");
  }
  if (!(options.weight >= 0.0) || !std::isfinite(options.weight)) {
    throw std::invalid_argument("grid_dijkstra: weight must be finite and >= 0");
  }
  const std::int32_t n = static_cast<std::int32_t>(map.combined.size());
  const std::uint16_t* const value = map.combined.data();
  constexpr double kInf = std::numeric_limits<double>::infinity();

  GridField field;
  field.cost.assign(n, kInf);
  field.parent.assign(n, -1);
  double* const cost = field.cost.data();
  std::int32_t* const parent = field.parent.data();

  // Step cost = len + len * w / (2 S) * (p_u + p_v): precompute the two factors
  // per step length so the inner loop is one add and one multiply-add.
  const double res = map.resolution;
  const double k = options.weight / (2.0 * static_cast<double>(kPotentialScale));
  const double len[2] = {res, res * std::sqrt(2.0)};
  const double lenk[2] = {len[0] * k, len[1] * k};
  std::int32_t offset[8];
  for (int s = 0; s < 8; ++s) offset[s] = kSteps[s].dr * width + kSteps[s].dc;

  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>> heap;
  for (std::int32_t s : sources) {
    if (s < 0 || s >= n || value[s] == kLethal || cost[s] == 0.0) continue;
    cost[s] = 0.0;
    heap.push({0.0, s});
  }

  // Targets still to settle; a per-cell flag so duplicates count once.
  std::vector<std::uint8_t> pending;
  std::size_t remaining = 0;
  if (!targets.empty()) {
    pending.assign(n, 0);
    for (std::int32_t t : targets) {
      if (t < 0 || t >= n || value[t] == kLethal || pending[t]) continue;
      pending[t] = 1;
      ++remaining;
    }
    if (remaining == 0) return field;  // nothing reachable to wait for
  }

  while (!heap.empty()) {
    const HeapEntry top = heap.top();
    heap.pop();
    const std::int32_t u = top.cell;
    // Lazy deletion: an entry is pushed only on a strict improvement, so the
    // entry with cost == cost[u] is popped once, when u is settled; others are stale.
    if (top.cost != cost[u]) continue;
    if (!pending.empty() && pending[u]) {
      pending[u] = 0;
      if (--remaining == 0) break;
    }
    const int c = u % width;
    const int r = u / width;
    const double pu = value[u];
    for (int s = 0; s < 8; ++s) {
      const Step& st = kSteps[s];
      const int nc = c + st.dc;
      const int nr = r + st.dr;
      if (nc < 0 || nr < 0 || nc >= width || nr >= height) continue;
      const std::int32_t v = u + offset[s];
      if (value[v] == kLethal) continue;
      if (st.diagonal && (value[u + st.dc] == kLethal || value[u + st.dr * width] == kLethal)) {
        continue;  // would cut the corner of a lethal cell
      }
      // (pu + pv) is an exact sum of two integers < 2^17, so the step cost is
      // bit-identical in both directions.
      const double d = top.cost + (len[st.diagonal] + lenk[st.diagonal] * (pu + value[v]));
      if (d < cost[v]) {
        cost[v] = d;
        parent[v] = u;
        heap.push({d, v});
      }
    }
  }
  return field;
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
  const std::int32_t n = static_cast<std::int32_t>(field.cost.size());
  if (target < 0 || target >= n || field.parent.size() != field.cost.size() ||
      !std::isfinite(field.cost[target])) {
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

}  // namespace laneplan::detail
