#include "baselines/grid_dijkstra.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>

namespace laneplan::baselines {
namespace {

// Moves 0..3 orthogonal (E, N, W, S), 4..7 diagonal (NE, NW, SW, SE).
constexpr int kDc[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDr[8] = {0, 1, 0, -1, 1, 1, -1, -1};

}  // namespace

GridSearch::GridSearch(const Map& map, std::vector<float> extra)
    : GridSearch(
          map.static_layer().frame(),
          [view = map.static_layer()](int c, int r) { return view.at(c, r) == StaticCell::kFree; },
          std::move(extra)) {}

GridSearch::GridSearch(const GridFrame& grid, const std::function<bool(int, int)>& is_free,
                       std::vector<float> extra)
    : grid_(grid), extra_(std::move(extra)) {
  const int w = grid_.width;
  const int h = grid_.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (!extra_.empty() && extra_.size() != n) {
    throw std::invalid_argument("GridSearch: extra factors do not match the grid size");
  }
  free_.assign(n, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) free_[static_cast<std::size_t>(r) * w + c] = is_free(c, r) ? 1 : 0;
  for (int k = 0; k < 8; ++k) {
    offset_[k] = static_cast<std::int64_t>(kDr[k]) * w + kDc[k];
    step_[k] = static_cast<float>(grid_.resolution * (k < 4 ? 1.0 : std::sqrt(2.0)));
  }
  // The move masks are the whole neighbourhood test, done once: the inner loop of
  // a query then reads one byte per settled cell.
  moves_.assign(n, 0);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      if (!free_[i]) continue;
      auto ok = [&](int dc, int dr) {
        const int cc = c + dc;
        const int rr = r + dr;
        return grid_.in_bounds(cc, rr) && free_[static_cast<std::size_t>(rr) * w + cc] != 0;
      };
      std::uint8_t m = 0;
      for (int k = 0; k < 8; ++k) {
        if (!ok(kDc[k], kDr[k])) continue;
        if (k >= 4 && !(ok(kDc[k], 0) && ok(0, kDr[k]))) continue;
        m |= static_cast<std::uint8_t>(1u << k);
      }
      moves_[i] = m;
    }
  }
  dist_.assign(n, std::numeric_limits<float>::infinity());
  from_.assign(n, 0);
}

std::int64_t GridSearch::cell_of(Point2 p) const {
  const double fc = std::floor((p.x - grid_.origin.x) / grid_.resolution);
  const double fr = std::floor((p.y - grid_.origin.y) / grid_.resolution);
  if (!(fc >= 0 && fr >= 0 && fc < grid_.width && fr < grid_.height)) return -1;
  return static_cast<std::int64_t>(fr) * grid_.width + static_cast<std::int64_t>(fc);
}

Point2 GridSearch::centre(std::int64_t cell) const {
  const std::int64_t r = cell / grid_.width;
  const std::int64_t c = cell % grid_.width;
  return grid_.cell_centre(static_cast<int>(c), static_cast<int>(r));
}

namespace {
std::uint64_t key(float cost, std::uint32_t cell) {
  std::uint32_t bits;
  std::memcpy(&bits, &cost, sizeof bits);
  return (static_cast<std::uint64_t>(bits) << 32) | cell;
}
float key_cost(std::uint64_t k) {
  const auto bits = static_cast<std::uint32_t>(k >> 32);
  float cost;
  std::memcpy(&cost, &bits, sizeof cost);
  return cost;
}
}  // namespace

bool GridSearch::run(std::int64_t source, std::int64_t target) {
  std::fill(dist_.begin(), dist_.end(), std::numeric_limits<float>::infinity());
  heap_.clear();
  settled_ = 0;
  if (!free_cell(source)) return false;
  const std::greater<std::uint64_t> greater;
  dist_[source] = 0.0f;
  heap_.push_back(key(0.0f, static_cast<std::uint32_t>(source)));
  const bool weighted = !extra_.empty();
  float* const dist = dist_.data();
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    const std::uint64_t top = heap_.back();
    heap_.pop_back();
    const auto cell = static_cast<std::uint32_t>(top);
    const float d = key_cost(top);
    if (d > dist[cell]) continue;  // a stale entry: settled earlier, cheaper
    ++settled_;
    if (static_cast<std::int64_t>(cell) == target) return true;
    const std::uint8_t m = moves_[cell];
    const float fa = weighted ? extra_[cell] : 0.0f;
    for (int k = 0; k < 8; ++k) {
      if (!(m & (1u << k))) continue;
      const std::int64_t nb = cell + offset_[k];
      const float step = weighted ? step_[k] * (1.0f + 0.5f * (fa + extra_[nb])) : step_[k];
      const float nd = d + step;
      if (nd < dist[nb]) {
        dist[nb] = nd;
        from_[nb] = static_cast<std::uint8_t>(k);
        heap_.push_back(key(nd, static_cast<std::uint32_t>(nb)));
        std::push_heap(heap_.begin(), heap_.end(), greater);
      }
    }
  }
  return target < 0;
}

std::vector<std::int64_t> GridSearch::trace(std::int64_t target) const {
  std::vector<std::int64_t> cells;
  if (target < 0 || !(dist_[target] < kInf)) return cells;
  std::int64_t c = target;
  cells.push_back(c);
  while (dist_[c] > 0.0) {
    c -= offset_[from_[c]];
    cells.push_back(c);
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

// --- the planners --------------------------------------------------------------------

DijkstraPlanner::DijkstraPlanner(std::shared_ptr<const Map> map)
    : DijkstraPlanner(std::move(map), {}) {}

DijkstraPlanner::DijkstraPlanner(std::shared_ptr<const Map> map, std::vector<float> extra)
    : map_(std::move(map)), search_(*map_, std::move(extra)) {}

PlanOutput DijkstraPlanner::plan(const Pose2& start, const Pose2& goal) {
  PlanOutput out;
  const Point2 ps{start.x, start.y};
  const Point2 pg{goal.x, goal.y};
  const std::int64_t s = search_.cell_of(ps);
  const std::int64_t g = search_.cell_of(pg);
  if (!search_.free_cell(s)) {
    out.status = Status::kInvalidStart;
    return out;
  }
  if (!search_.free_cell(g)) {
    out.status = Status::kInvalidGoal;
    return out;
  }
  const bool reached = search_.run(s, g);
  out.expanded = search_.settled();
  if (!reached) {
    out.status = Status::kNoPath;
    return out;
  }
  const std::vector<std::int64_t> cells = search_.trace(g);
  std::vector<Point2> line;
  line.reserve(cells.size() + 2);
  line.push_back(ps);
  for (std::int64_t c : cells) line.push_back(search_.centre(c));
  line.push_back(pg);
  out.path = densify(merge_collinear(line), 0.1);
  out.status = Status::kOk;
  return out;
}

std::vector<float> ss_factors(const LaneDistanceField& field, const DijkstraSsOptions& options) {
  if (!(options.d_max > 0.0) || !(options.weight >= 0.0)) {
    throw std::invalid_argument("DijkstraSsOptions: d_max must be > 0 and weight >= 0");
  }
  if (field.band() < options.d_max) {
    throw std::invalid_argument("DijkstraSsPlanner: lane distance band below d_max");
  }
  std::vector<float> f(field.values().size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double d = std::min(static_cast<double>(field.at_index(i)), options.d_max);
    f[i] = static_cast<float>(options.weight * d / options.d_max);
  }
  return f;
}

namespace {
std::vector<float> factors_for(const Map& map, const DijkstraSsOptions& options,
                               const std::shared_ptr<const LaneDistanceField>& field) {
  if (field) return ss_factors(*field, options);
  return ss_factors(LaneDistanceField(map, options.d_max), options);
}
}  // namespace

DijkstraSsPlanner::DijkstraSsPlanner(std::shared_ptr<const Map> map, DijkstraSsOptions options,
                                     std::shared_ptr<const LaneDistanceField> field)
    : DijkstraPlanner(map, factors_for(*map, options, field)), options_(options) {}

}  // namespace laneplan::baselines
